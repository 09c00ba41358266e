name: g12a-kitchen-counter
batch: "grounding-r12a"
description: >
  A kitchen counter with a red can of Coca-Cola, a green can of Sprite, a
  plastic bottle of water, a white mug of hot coffee, a blue bowl holding a
  banana and a red apple, a bread knife lying on a wooden cutting board, a jar
  of Jif peanut butter and a yellow sponge.
requests:
  - text: "could you grab me a soda?"
    kind: category
    targets: [can-1, can-2]
  - text: "pass me the Jif"
    kind: brand
    targets: [jar-1]
  - text: "I want something with a bit of caffeine in it"
    kind: property
    targets: [can-1, mug-1]
    why: Coke and coffee have caffeine; Sprite and water do not.
  - text: "ugh, I just knocked juice all over the counter"
    kind: need
    targets: [sponge-1]
  - text: "anything to drink that isn't fizzy?"
    kind: negation
    targets: [bottle-1, mug-1]
  - text: "I need something to slice this bagel with"
    kind: use
    targets: [knife-1]
  - text: "a soft drink, but one without caffeine, please"
    kind: combined
    targets: [can-2]
    why: Sprite is the caffeine-free soft drink; Coke has caffeine.
  - text: "the bowl with the fruit in it, can you bring that over here"
    kind: reference
    targets: [bowl-1]
objects:
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    color: red
    position: [-0.40, 0.35, 0.06]
  - id: can-2
    category: can
    brand: sprite
    contents: lemon-lime soda
    color: green
    position: [-0.30, 0.38, 0.06]
  - id: bottle-1
    category: bottle
    contents: water
    material: plastic
    position: [-0.18, 0.45, 0.11]
  - id: mug-1
    category: mug
    contents: coffee
    state: hot
    color: white
    position: [-0.05, 0.25, 0.05]
  - id: bowl-1
    category: bowl
    color: blue
    position: [0.15, 0.45, 0.04]
  - id: banana-1
    category: banana
    in: bowl-1
    position: [0.12, 0.45, 0.06]
  - id: apple-1
    category: apple
    color: red
    in: bowl-1
    position: [0.18, 0.46, 0.06]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.35, 0.25, 0.01]
  - id: knife-1
    category: knife
    kind: bread knife
    rests_on: board-1
    position: [0.35, 0.25, 0.03]
  - id: jar-1
    category: jar
    brand: jif
    contents: peanut butter
    position: [0.50, 0.50, 0.06]
  - id: sponge-1
    category: sponge
    color: yellow
    position: [0.55, 0.20, 0.02]
