name: g10b-kitchen-counter
batch: "grounding-r10b"
description: >
  A kitchen counter with a red can of Coca-Cola and a green can of Sprite, a
  plastic bottle of water, a white mug of hot coffee that the user has been
  sipping from, a ripe banana, a red apple and a green apple, a bread knife
  lying on a wooden cutting board, a jar of Jif peanut butter and a yellow
  sponge over by the sink.
requests:
  - text: "Could you grab me a piece of fruit?"
    kind: category
    targets: [banana-1, apple-1, apple-2]
  - text: "Toss me the Sprite."
    kind: brand
    targets: [can-2]
  - text: "Anything fizzy on there?"
    kind: property
    targets: [can-1, can-2]
  - text: "I'm absolutely parched."
    kind: need
    targets: [can-1, can-2, bottle-1, mug-1]
    why: any of the drinks would do for thirst.
  - text: "An apple — just not the red one."
    kind: negation
    targets: [apple-2]
  - text: "I need something to slice this loaf with."
    kind: use
    targets: [knife-1]
  - text: "Something with caffeine in it that isn't hot."
    kind: combined
    targets: [can-1]
    why: Coca-Cola has caffeine, Sprite has none, and the coffee is hot.
  - text: "Pass me back the one I've been sipping from."
    kind: reference
    targets: [mug-1]
    why: the description says the user has been sipping from the coffee mug.
objects:
  - id: can-1
    category: can
    brand: "coca-cola"
    contents: cola
    color: red
    position: [-0.40, 0.30, 0.06]
  - id: can-2
    category: can
    brand: sprite
    contents: lemon-lime soda
    color: green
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
    position: [0.05, 0.15, 0.05]
  - id: banana-1
    category: banana
    state: ripe
    position: [0.20, 0.35, 0.02]
  - id: apple-1
    category: apple
    color: red
    position: [0.30, 0.30, 0.04]
  - id: apple-2
    category: apple
    color: green
    position: [0.36, 0.36, 0.04]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.10, 0.45, 0.01]
  - id: knife-1
    category: knife
    kind: bread knife
    position: [0.10, 0.45, 0.025]
    rests_on: board-1
  - id: jar-1
    category: jar
    contents: peanut butter
    brand: jif
    position: [-0.05, 0.50, 0.06]
  - id: sponge-1
    category: sponge
    color: yellow
    position: [0.50, 0.55, 0.015]
