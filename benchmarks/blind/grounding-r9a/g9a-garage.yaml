name: g9a-garage
batch: "grounding-r9a"
description: >
  A garage shelf with a can of WD-40, a quart of Castrol motor oil, a jug of
  blue windscreen washer fluid, a tyre pressure gauge, an adjustable wrench, a
  pair of pliers, a flashlight, a pack of AA batteries, a rag, and a pair of
  work gloves.
requests:
  - text: this hinge won't stop squeaking
    kind: need
    targets: [wd40-1, oil-1]
    why: WD-40 is the obvious fix, though a drop of motor oil would do
  - text: I need to loosen this nut
    kind: use
    targets: [wrench-1, pliers-1]
  - text: the Castrol
    kind: brand
    targets: [oil-1]
  - text: that blue stuff, it goes in the car
    kind: reference
    targets: [jug-1]
  - text: a torch or some batteries
    kind: alternative
    targets: [flashlight-1, batteries-1]
  - text: anything flammable
    kind: property
    targets: [wd40-1, oil-1, jug-1]
    why: WD-40 aerosol, motor oil and alcohol-based washer fluid can all burn
  - text: gloves, but not work gloves, something disposable
    kind: combined
    targets: []
    why: the only gloves are work gloves
objects:
  - {id: wd40-1, category: spray can, brand: wd-40, position: [-0.50, 0.20, 0.10]}
  - {id: oil-1, category: motor oil, brand: castrol, position: [-0.35, 0.25, 0.12]}
  - {id: jug-1, category: jug, contents: washer fluid, color: blue, position: [-0.15, 0.30, 0.15]}
  - {id: gauge-1, category: tyre pressure gauge, position: [0.00, 0.15, 0.01]}
  - {id: wrench-1, category: wrench, kind: adjustable, position: [0.10, 0.20, 0.01]}
  - {id: pliers-1, category: pliers, position: [0.20, 0.22, 0.01]}
  - {id: flashlight-1, category: flashlight, position: [0.30, 0.25, 0.03]}
  - {id: batteries-1, category: batteries, kind: AA, position: [0.40, 0.20, 0.01]}
  - {id: rag-1, category: rag, position: [0.50, 0.30, 0.01]}
  - {id: gloves-1, category: gloves, kind: work, position: [0.60, 0.25, 0.02]}
