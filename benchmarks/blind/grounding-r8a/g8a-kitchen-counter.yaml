name: g8a-kitchen-counter
batch: "grounding-r8a"
description: >
  A kitchen counter with a can of Coke, a can of Diet Coke, a glass bottle of
  San Pellegrino sparkling water, a carton of orange juice, a white mug of hot
  black coffee, a banana, two green apples, a bread knife, a wooden cutting
  board with a lemon sitting on it, and a roll of paper towels.
requests:
  - text: could you pass me a piece of fruit?
    kind: category
    targets: [banana-1, apple-1, apple-2]
    why: the lemon is a fruit, but nobody asking for a piece of fruit wants a lemon to eat
  - text: Pass me the Pellegrino, please.
    kind: brand
    targets: [bottle-1]
  - text: anything on here with caffeine?
    kind: property
    targets: [can-1, can-2, mug-1]
    why: both colas and the coffee have caffeine
  - text: Ugh, I just got orange juice all over my fingers.
    kind: need
    targets: [paper-towel-1]
  - text: A soda. Not the diet one, though.
    kind: negation
    targets: [can-1]
  - text: I'd like something fizzy, but without any sugar.
    kind: combined
    targets: [can-2, bottle-1]
    why: Diet Coke and sparkling water are both fizzy and sugar-free; regular Coke has sugar
  - text: what can I slice the bread with?
    kind: use
    targets: [knife-1]
  - text: Either an apple or the banana is fine.
    kind: alternative
    targets: [apple-1, apple-2, banana-1]
objects:
  - {id: can-1, category: can, brand: coke, contents: cola, position: [-0.45, 0.35, 0.06]}
  - {id: can-2, category: can, brand: diet coke, contents: cola, position: [-0.36, 0.38, 0.06]}
  - {id: bottle-1, category: bottle, brand: san pellegrino, contents: sparkling water, material: glass, position: [-0.25, 0.50, 0.12]}
  - {id: carton-1, category: carton, contents: orange juice, position: [-0.12, 0.55, 0.10]}
  - {id: mug-1, category: mug, contents: black coffee, color: white, state: hot, position: [0.02, 0.22, 0.05]}
  - {id: banana-1, category: banana, position: [0.15, 0.40, 0.02]}
  - {id: apple-1, category: apple, color: green, position: [0.25, 0.30, 0.04]}
  - {id: apple-2, category: apple, color: green, position: [0.30, 0.36, 0.04]}
  - {id: knife-1, category: bread knife, position: [0.38, 0.15, 0.01]}
  - {id: board-1, category: cutting board, material: wood, position: [0.42, 0.45, 0.01]}
  - {id: lemon-1, category: lemon, rests_on: board-1, position: [0.42, 0.45, 0.05]}
  - {id: paper-towel-1, category: paper towels, position: [0.55, 0.60, 0.14]}
