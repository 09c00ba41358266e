name: g10a-coffee-station
batch: "grounding-r10a"
description: >
  At the office coffee station: a Keurig machine, a box of Starbucks K-cups, a
  jar of sugar cubes, a carton of oat milk, two clean paper cups, a dirty
  ceramic mug someone left behind, a teapot of hot green tea, a box of Lipton
  tea bags, a cup holding wooden stirrers, and a plate with three glazed
  donuts.
requests:
  - text: Is there anything hot that's ready to pour right now?
    kind: property
    targets: [teapot-1]
  - text: The Starbucks pods, please.
    kind: brand
    targets: [box-1]
  - text: I need something to stir my coffee with.
    kind: use
    targets: [cup-3]
    why: the stirrers are in that cup
  - text: Any cup that isn't dirty.
    kind: negation
    targets: [cup-1, cup-2]
    why: the mug is dirty and the third cup is full of stirrers
  - text: I'll take a pastry.
    kind: category
    targets: [donut-1, donut-2, donut-3]
  - text: The green tea or the Lipton, either's fine.
    kind: alternative
    targets: [teapot-1, box-2]
  - text: Someone left that mug dirty again. Hand it here, I'll wash it.
    kind: reference
    targets: [mug-1]
  - text: Is there any decaf coffee?
    kind: combined
    targets: []
    why: nothing says the Starbucks pods are decaf
objects:
  - id: machine-1
    category: coffee maker
    brand: keurig
    position: [-0.45, 0.50, 0.18]
  - id: box-1
    category: box
    brand: starbucks
    contents: coffee pods
    position: [-0.28, 0.40, 0.06]
  - id: jar-1
    category: jar
    contents: sugar cubes
    position: [-0.15, 0.35, 0.06]
  - id: carton-1
    category: carton
    contents: oat milk
    position: [-0.05, 0.45, 0.12]
  - id: cup-1
    category: cup
    material: paper
    state: clean
    position: [0.05, 0.20, 0.05]
  - id: cup-2
    category: cup
    material: paper
    state: clean
    position: [0.05, 0.20, 0.06]
    rests_on: cup-1
  - id: mug-1
    category: mug
    material: ceramic
    state: dirty
    position: [0.15, 0.18, 0.05]
  - id: teapot-1
    category: teapot
    contents: green tea
    temperature: hot
    position: [0.25, 0.45, 0.09]
  - id: box-2
    category: box
    brand: lipton
    contents: tea bags
    position: [0.35, 0.35, 0.04]
  - id: cup-3
    category: cup
    contents: wooden stirrers
    position: [0.42, 0.22, 0.05]
  - id: plate-1
    category: plate
    position: [0.50, 0.45, 0.01]
  - id: donut-1
    category: donut
    kind: glazed
    rests_on: plate-1
    position: [0.47, 0.44, 0.03]
  - id: donut-2
    category: donut
    kind: glazed
    rests_on: plate-1
    position: [0.53, 0.44, 0.03]
  - id: donut-3
    category: donut
    kind: glazed
    rests_on: plate-1
    position: [0.50, 0.49, 0.03]
