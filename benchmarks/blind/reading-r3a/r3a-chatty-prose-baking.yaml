name: "r3a-chatty-prose-baking"
style: "chatty-prose"
batch: "reading-r3a"
description: >
  So my mum's coming over on Sunday and I promised her I'd finally have a go at
  her lemon drizzle recipe, which she has been going on about since roughly
  2019. I got about halfway through setting up and then the doorbell went, so
  it's a bit of a mess, sorry. There's the big glass mixing bowl in the middle
  with three eggs in it, I haven't cracked them yet. Left of it is a bag of
  flour, and I think I left the wooden spoon lying right in front of the bowl.
  The measuring jug is somewhere at the back, and my phone is propped up against
  it because the recipe's on there. I was going to use the whisk but it's still
  in the dishwasher, honestly don't ask. Oh, and the cat's water bowl is on the
  floor by the table leg, so mind your feet.
requests:
  - text: "can you pass me an egg"
    targets: ["egg-1", "egg-2", "egg-3"]
  - text: "hand me the flour"
    targets: ["bag-1"]
  - text: "the wooden spoon"
    targets: ["spoon-1"]
  - text: "the whisk, please"
    targets: []
  - text: "the thing with the recipe on it"
    targets: ["phone-1"]
objects:
  - id: "bowl-1"
    category: "bowl"
    position: [0.00, 0.45, 0.06]
    material: "glass"
    kind: "mixing"
  - id: "egg-1"
    category: "egg"
    position: [-0.03, 0.44, 0.04]
    in: "bowl-1"
  - id: "egg-2"
    category: "egg"
    position: [0.03, 0.44, 0.04]
    in: "bowl-1"
  - id: "egg-3"
    category: "egg"
    position: [0.00, 0.48, 0.04]
    in: "bowl-1"
  - id: "bag-1"
    category: "bag"
    position: [-0.35, 0.45, 0.08]
    contents: "flour"
  - id: "spoon-1"
    category: "spoon"
    position: [0.00, 0.22, 0.01]
    material: "wooden"
  - id: "jug-1"
    category: "measuring jug"
    position: [0.10, 0.78, 0.08]
  - id: "phone-1"
    category: "phone"
    position: [0.10, 0.72, 0.06]
