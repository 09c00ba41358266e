name: g5a-kitchen-counter
batch: "grounding-r5a"
description: >
  On the kitchen counter there is a red can of Coca-Cola, a silver can of Diet
  Coke, a green glass bottle of San Pellegrino sparkling water, a carton of
  orange juice, a ripe banana, two green apples, a chef's knife, a wooden
  cutting board with half a lemon sitting on it, and a roll of paper towels.
requests:
  - text: "Could you grab me a soda?"
    kind: category
    targets: [can-1, can-2]
    why: Both colas are sodas; most people would not call plain sparkling water a soda.
  - text: "Pass the Pellegrino, would you."
    kind: brand
    targets: [bottle-1]
  - text: "I want something fizzy, but nothing with sugar in it."
    kind: combined
    targets: [can-2, bottle-1]
    why: Diet Coke and sparkling water are both fizzy and sugar-free; regular Coke has sugar.
  - text: "Ugh, I just knocked juice all over the floor."
    kind: need
    targets: [towel-1]
  - text: "I need something to slice this loaf with."
    kind: use
    targets: [knife-1]
  - text: "I'd like a piece of fruit, just not an apple."
    kind: negation
    targets: [banana-1, lemon-1]
    why: The banana is the obvious pick; the half lemon is still a fruit that is not an apple.
  - text: "Either the regular Coke or the OJ, I'm not fussy."
    kind: alternative
    targets: [can-1, carton-1]
  - text: "That lemon's drying out. Hand me the board it's sitting on."
    kind: reference
    targets: [board-1]
objects:
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    color: red
    position: [-0.42, 0.35, 0.06]
  - id: can-2
    category: can
    brand: diet coke
    contents: diet cola
    color: silver
    position: [-0.33, 0.38, 0.06]
  - id: bottle-1
    category: bottle
    brand: san pellegrino
    contents: sparkling water
    material: glass
    color: green
    position: [-0.22, 0.45, 0.12]
  - id: carton-1
    category: carton
    contents: orange juice
    position: [-0.08, 0.50, 0.12]
  - id: banana-1
    category: banana
    state: ripe
    position: [0.05, 0.22, 0.02]
  - id: apple-1
    category: apple
    color: green
    position: [0.15, 0.25, 0.04]
  - id: apple-2
    category: apple
    color: green
    position: [0.21, 0.28, 0.04]
  - id: knife-1
    category: knife
    kind: chef's knife
    position: [0.30, 0.15, 0.01]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.38, 0.32, 0.01]
  - id: lemon-1
    category: lemon
    state: cut in half
    rests_on: board-1
    position: [0.38, 0.33, 0.04]
  - id: towel-1
    category: paper towel roll
    position: [0.52, 0.55, 0.13]
