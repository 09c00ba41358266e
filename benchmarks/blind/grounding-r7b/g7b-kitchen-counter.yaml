name: g7b-kitchen-counter
batch: "grounding-r7b"
description: >
  A kitchen counter. On the left are a can of Coca-Cola and a can of Diet Coke,
  and next to them a white mug of hot coffee. In the middle there is a banana,
  a green apple, and a chef's knife lying on a wooden cutting board. Towards the
  back stand a bottle of olive oil and a jar of Nutella, and by the sink on the
  right are a yellow sponge and a folded dish towel.
requests:
  - text: "Could you hand me a piece of fruit?"
    kind: category
    targets: [banana-1, apple-1]
  - text: "Where's the Nutella? Pass it over, would you."
    kind: brand
    targets: [jar-1]
  - text: "I need something with caffeine in it or I won't survive this morning."
    kind: property
    targets: [can-1, can-2, mug-1]
    why: "Coke, Diet Coke and coffee all contain caffeine."
  - text: "Oh no, I just knocked juice all over the floor."
    kind: need
    targets: [sponge-1, towel-1]
    why: "Either the sponge or the dish towel can mop up a spill."
  - text: "A soda, but not the diet one."
    kind: negation
    targets: [can-1]
  - text: "The coffee I poured a minute ago, can you bring it over?"
    kind: reference
    targets: [mug-1]
  - text: "Something sweet to eat that isn't fruit."
    kind: combined
    targets: [jar-1]
    why: "Nutella is the only sweet food that is not fruit; the sodas are drinks, not something to eat."
  - text: "What can I slice this loaf with?"
    kind: use
    targets: [knife-1]
objects:
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    position: [-0.50, 0.25, 0.06]
  - id: can-2
    category: can
    brand: diet coke
    contents: cola
    position: [-0.42, 0.27, 0.06]
  - id: mug-1
    category: mug
    contents: coffee
    color: white
    state: hot
    position: [-0.30, 0.22, 0.05]
  - id: banana-1
    category: banana
    position: [-0.10, 0.20, 0.02]
  - id: apple-1
    category: apple
    color: green
    position: [0.00, 0.18, 0.04]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.10, 0.30, 0.01]
  - id: knife-1
    category: knife
    type: chef's knife
    position: [0.10, 0.30, 0.025]
    rests_on: board-1
  - id: bottle-1
    category: bottle
    contents: olive oil
    position: [-0.05, 0.50, 0.12]
  - id: jar-1
    category: jar
    brand: nutella
    contents: chocolate hazelnut spread
    position: [0.08, 0.52, 0.07]
  - id: sponge-1
    category: sponge
    color: yellow
    position: [0.40, 0.30, 0.02]
  - id: towel-1
    category: dish towel
    state: folded
    position: [0.50, 0.20, 0.01]
