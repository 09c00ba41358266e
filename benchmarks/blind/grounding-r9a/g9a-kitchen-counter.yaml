name: g9a-kitchen-counter
batch: "grounding-r9a"
description: >
  On the kitchen counter there is a cold can of Coca-Cola, a can of Sprite, a
  carton of orange juice, a white mug of hot coffee, a banana, two red apples,
  a bread knife, a wooden spoon, and a roll of paper towels.
requests:
  - text: could you grab me something fizzy
    kind: property
    targets: [can-1, can-2]
  - text: hand me the Sprite please
    kind: brand
    targets: [can-2]
  - text: I skipped breakfast and I'm starving
    kind: need
    targets: [banana-1, apple-1, apple-2]
  - text: a drink that isn't in a can
    kind: negation
    targets: [carton-1, mug-1]
  - text: I need to slice this loaf
    kind: use
    targets: [knife-1]
  - text: an apple or a banana, either's fine
    kind: alternative
    targets: [banana-1, apple-1, apple-2]
  - text: something cold with caffeine
    kind: combined
    targets: [can-1]
    why: the coffee has caffeine but is hot; the Coke is cold and caffeinated
objects:
  - {id: can-1, category: can, brand: coca-cola, contents: cola, state: cold, position: [-0.40, 0.30, 0.06]}
  - {id: can-2, category: can, brand: sprite, contents: lemon-lime soda, position: [-0.30, 0.32, 0.06]}
  - {id: carton-1, category: carton, contents: orange juice, position: [-0.15, 0.35, 0.10]}
  - {id: mug-1, category: mug, contents: coffee, color: white, state: hot, position: [0.00, 0.20, 0.05]}
  - {id: banana-1, category: banana, position: [0.15, 0.25, 0.02]}
  - {id: apple-1, category: apple, color: red, position: [0.25, 0.30, 0.04]}
  - {id: apple-2, category: apple, color: red, position: [0.30, 0.22, 0.04]}
  - {id: knife-1, category: bread knife, position: [0.40, 0.15, 0.01]}
  - {id: spoon-1, category: wooden spoon, material: wood, position: [0.45, 0.30, 0.01]}
  - {id: towel-1, category: paper towel roll, position: [0.55, 0.40, 0.12]}
