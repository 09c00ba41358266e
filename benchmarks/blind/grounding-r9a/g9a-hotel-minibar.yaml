name: g9a-hotel-minibar
batch: "grounding-r9a"
description: >
  On top of a hotel minibar sit a small bottle of Absolut vodka, a can of
  Schweppes ginger ale, a bottle of Fiji water, a Toblerone, a bag of salted
  cashews, a packet of Pringles, a Nespresso coffee pod, two clean glasses and
  a bottle opener.
requests:
  - text: a nut-free snack
    kind: combined
    targets: [pringles-1]
    why: the Toblerone has almond nougat and the cashews are nuts
  - text: anything salty
    kind: property
    targets: [cashews-1, pringles-1]
  - text: the Toblerone
    kind: brand
    targets: [toblerone-1]
  - text: a juice
    kind: category
    targets: []
    why: there is no juice on the minibar
  - text: the ginger ale or the water, I'll mix it myself
    kind: alternative
    targets: [can-1, bottle-2]
  - text: a clean glass
    kind: category
    targets: [glass-1, glass-2]
  - text: some water, not the vodka, obviously
    kind: negation
    targets: [bottle-2]
objects:
  - {id: bottle-1, category: bottle, brand: absolut, contents: vodka, size: 1, position: [-0.30, 0.25, 0.07]}
  - {id: can-1, category: can, brand: schweppes, contents: ginger ale, position: [-0.20, 0.25, 0.06]}
  - {id: bottle-2, category: bottle, brand: fiji, contents: water, position: [-0.10, 0.28, 0.10]}
  - {id: toblerone-1, category: chocolate bar, brand: toblerone, position: [0.00, 0.20, 0.02]}
  - {id: cashews-1, category: bag of nuts, contents: cashews, flavor: salted, position: [0.10, 0.22, 0.03]}
  - {id: pringles-1, category: crisps, brand: pringles, position: [0.20, 0.28, 0.08]}
  - {id: pod-1, category: coffee pod, brand: nespresso, position: [0.28, 0.18, 0.01]}
  - {id: glass-1, category: glass, state: clean, position: [0.35, 0.25, 0.05]}
  - {id: glass-2, category: glass, state: clean, position: [0.40, 0.25, 0.05]}
  - {id: opener-1, category: bottle opener, position: [0.48, 0.15, 0.01]}
