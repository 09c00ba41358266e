name: g13b-kitchen-counter
batch: "grounding-r13b"
description: >
  On the kitchen counter there is a can of Coca-Cola and a can of Diet Coke,
  a bottle of Heinz ketchup, a red apple, a banana, and a wooden cutting board
  with a chef's knife lying on it. A glass bowl holds two lemons. There is a
  mug of hot coffee that was just poured, and a carton of milk.
requests:
  - text: "Could you grab me a piece of fruit to eat?"
    kind: category
    targets: [apple-1, banana-1]
    why: "Lemons are fruit but nobody eats one plain as a snack."
  - text: "Pass me the Heinz, would you?"
    kind: brand
    targets: [bottle-1]
  - text: "Anything here with caffeine in it?"
    kind: property
    targets: [can-1, can-2, mug-1]
    why: "Both colas and the coffee contain caffeine."
  - text: "These fries are begging for something to dip them in."
    kind: need
    targets: [bottle-1]
  - text: "A soda, but not the diet one."
    kind: negation
    targets: [can-1]
  - text: "Can you find me something to slice this loaf?"
    kind: use
    targets: [knife-1]
  - text: "Something fizzy with zero sugar."
    kind: combined
    targets: [can-2]
  - text: "Bring me the one that was just poured, please."
    kind: reference
    targets: [mug-1]
    why: "Only the coffee was just poured."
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
    position: [-0.25, 0.32, 0.06]
  - id: bottle-1
    category: bottle
    brand: heinz
    contents: ketchup
    position: [-0.10, 0.42, 0.10]
  - id: apple-1
    category: apple
    color: red
    position: [0.05, 0.22, 0.04]
  - id: banana-1
    category: banana
    position: [0.16, 0.24, 0.02]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.00, 0.10, 0.01]
  - id: knife-1
    category: knife
    kind: chef's knife
    position: [0.00, 0.10, 0.025]
    rests_on: board-1
  - id: bowl-1
    category: bowl
    material: glass
    position: [0.32, 0.36, 0.04]
  - id: lemon-1
    category: lemon
    position: [0.30, 0.36, 0.05]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [0.34, 0.37, 0.05]
    in: bowl-1
  - id: mug-1
    category: mug
    contents: coffee
    state: hot
    position: [0.40, 0.15, 0.05]
  - id: carton-1
    category: carton
    contents: milk
    position: [0.48, 0.40, 0.10]
