name: g12b-kitchen-counter
batch: "grounding-r12b"
description: >
  A kitchen counter. On the left are a can of Coca-Cola and a can of Diet Coke,
  next to a carton of orange juice and a glass bottle of sparkling water. In the
  middle sit a bunch of bananas, a red apple and a green apple. On the right are
  a chef's knife, a wooden spoon, a bag of Doritos, and a mug of hot coffee.
requests:
  - text: could you grab me some fruit?
    kind: category
    targets: [banana-1, apple-1, apple-2]
  - text: pass the Diet Coke, please
    kind: brand
    targets: [can-2]
  - text: I'm in the mood for something fizzy
    kind: property
    targets: [can-1, can-2, bottle-1]
  - text: I'm fading fast, I need a pick-me-up
    kind: need
    targets: [can-1, can-2, mug-1]
    why: the coffee and both colas have caffeine
  - text: an apple, just not the red one
    kind: negation
    targets: [apple-2]
  - text: something to stir the sauce with
    kind: use
    targets: [spoon-1]
  - text: I want bubbles but I'm off sugar this month
    kind: combined
    targets: [can-2, bottle-1]
    why: fizzy and sugar-free - the Diet Coke and the sparkling water
  - text: could you hand me that mug before it goes cold?
    kind: reference
    targets: [mug-1]
objects:
  - {id: can-1, category: can, brand: coca-cola, contents: cola, position: [-0.55, 0.30, 0.06]}
  - {id: can-2, category: can, brand: diet coke, contents: cola, position: [-0.46, 0.32, 0.06]}
  - {id: carton-1, category: carton, contents: orange juice, position: [-0.36, 0.40, 0.12]}
  - {id: bottle-1, category: bottle, contents: sparkling water, material: glass, position: [-0.26, 0.42, 0.14]}
  - {id: banana-1, category: banana, position: [-0.08, 0.35, 0.03]}
  - {id: apple-1, category: apple, color: red, position: [0.04, 0.28, 0.04]}
  - {id: apple-2, category: apple, color: green, position: [0.12, 0.30, 0.04]}
  - {id: knife-1, category: knife, type: chef's knife, position: [0.26, 0.18, 0.01]}
  - {id: spoon-1, category: spoon, material: wood, position: [0.34, 0.20, 0.01]}
  - {id: bag-1, category: bag, brand: doritos, contents: tortilla chips, position: [0.44, 0.40, 0.10]}
  - {id: mug-1, category: mug, contents: coffee, state: hot, position: [0.56, 0.26, 0.05]}
