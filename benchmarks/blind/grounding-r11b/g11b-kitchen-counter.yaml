name: g11b-kitchen-counter
batch: "grounding-r11b"
description: >
  On the kitchen counter there is a cold can of Coca-Cola and a can of Sprite,
  a plastic bottle of water, a white mug of hot coffee, a banana, a green apple,
  a bread knife lying on a wooden cutting board, a jar of Jif peanut butter,
  and a yellow sponge by the sink.
requests:
  - text: "Grab me a soda, would you?"
    kind: category
    targets: [can-1, can-2]
  - text: "Is there a Pepsi anywhere? I'd kill for one."
    kind: brand
    targets: []
    why: "The only cola is Coca-Cola; nothing here is Pepsi."
  - text: "Anything around with caffeine in it?"
    kind: property
    targets: [can-1, mug-1]
    why: "Coke and coffee have caffeine; Sprite, water and the food do not."
  - text: "Oh no, I just knocked juice all over the counter."
    kind: need
    targets: [sponge-1]
  - text: "I could go for some fruit, just not the banana."
    kind: negation
    targets: [apple-1]
  - text: "What can I slice this sourdough loaf with?"
    kind: use
    targets: [knife-1]
  - text: "I want something bubbly, but caffeine keeps me up at night."
    kind: combined
    targets: [can-2]
    why: "Fizzy rules out the water and coffee; caffeine rules out the Coke."
  - text: "The coffee I poured a minute ago, can you bring it over?"
    kind: reference
    targets: [mug-1]
objects:
  - id: can-1
    category: can
    brand: "coca-cola"
    contents: cola
    state: cold
    position: [-0.40, 0.30, 0.06]
  - id: can-2
    category: can
    brand: "sprite"
    contents: lemon-lime soda
    position: [-0.30, 0.32, 0.06]
  - id: bottle-1
    category: bottle
    contents: water
    material: plastic
    position: [-0.18, 0.40, 0.11]
  - id: mug-1
    category: mug
    contents: coffee
    color: white
    state: hot
    position: [0.05, 0.20, 0.05]
  - id: banana-1
    category: banana
    position: [0.20, 0.35, 0.02]
  - id: apple-1
    category: apple
    color: green
    position: [0.28, 0.28, 0.04]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.00, 0.45, 0.01]
  - id: knife-1
    category: bread knife
    position: [0.00, 0.45, 0.03]
    rests_on: board-1
  - id: jar-1
    category: jar
    brand: "jif"
    contents: peanut butter
    position: [0.38, 0.45, 0.06]
  - id: sponge-1
    category: sponge
    color: yellow
    position: [0.50, 0.15, 0.02]
