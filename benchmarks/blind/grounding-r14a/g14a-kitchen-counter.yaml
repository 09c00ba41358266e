name: g14a-kitchen-counter
batch: "grounding-r14a"
description: >
  On the kitchen counter there is a can of Coca-Cola, a can of Diet Coke, a
  glass bottle of San Pellegrino sparkling water and a carton of orange juice.
  Beside them sit a ripe banana and two green apples. There is a bread knife
  next to a wooden cutting board with half a lemon on it, and a white mug of
  hot black coffee at the back.
requests:
  - text: "Could you grab me a soda?"
    kind: category
    targets: [can-1, can-2]
    why: the Coke and the Diet Coke are sodas; sparkling water is not usually called a soda
  - text: "pass the Pellegrino"
    kind: brand
    targets: [bottle-1]
  - text: "Is there anything fizzy here?"
    kind: property
    targets: [can-1, can-2, bottle-1]
  - text: "Is there a Pepsi in here somewhere?"
    kind: brand
    targets: []
    why: both colas are Coca-Cola products
  - text: "A Coke, but not the diet one."
    kind: negation
    targets: [can-1]
  - text: "I need something to slice this loaf with."
    kind: use
    targets: [knife-1]
  - text: "Something to drink with no caffeine that isn't bubbly"
    kind: combined
    targets: [carton-1]
    why: coffee and colas have caffeine, the sparkling water is bubbly
  - text: "Hand me whatever's sitting on the board."
    kind: reference
    targets: [lemon-1]
objects:
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    position: [-0.35, 0.30, 0.06]
  - id: can-2
    category: can
    brand: diet coke
    contents: cola
    position: [-0.27, 0.32, 0.06]
  - id: bottle-1
    category: bottle
    brand: san pellegrino
    contents: sparkling water
    material: glass
    position: [-0.18, 0.40, 0.12]
  - id: carton-1
    category: carton
    contents: orange juice
    position: [-0.05, 0.42, 0.12]
  - id: banana-1
    category: banana
    state: ripe
    position: [0.10, 0.20, 0.02]
  - id: apple-1
    category: apple
    color: green
    position: [0.18, 0.22, 0.04]
  - id: apple-2
    category: apple
    color: green
    position: [0.24, 0.18, 0.04]
  - id: knife-1
    category: knife
    kind: bread
    position: [0.30, 0.08, 0.01]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.38, 0.18, 0.01]
  - id: lemon-1
    category: lemon
    state: half
    position: [0.38, 0.18, 0.04]
    rests_on: board-1
  - id: mug-1
    category: mug
    color: white
    contents: coffee
    state: hot
    position: [0.05, 0.55, 0.05]
