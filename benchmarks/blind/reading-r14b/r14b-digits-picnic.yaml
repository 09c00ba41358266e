name: r14b-digits-picnic
batch: "reading-r14b"
style: "digits"
description: >-
  Picnic table at the park, set up for 6. There's a stack of 6 paper plates, 2
  packs of napkins and 4 plastic cups, 2 red and 2 blue. The cooler at the end
  has 3 cans of soda in it. Also 1 bag of chips and a pair of tongs by the grill
  side.
requests:
  - text: a red cup
    targets: [cup-1, cup-2]
  - text: a can of soda
    targets: [can-1, can-2, can-3]
  - text: the tongs
    targets: [tongs-1]
  - text: the top plate
    targets: [plate-6]
  - text: a plate
    targets: [plate-1, plate-2, plate-3, plate-4, plate-5, plate-6]
  - text: hand me the chips
    targets: [bag-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.30, 0.30, 0.002]
    material: paper
  - id: plate-2
    category: plate
    position: [-0.30, 0.30, 0.006]
    rests_on: plate-1
    material: paper
  - id: plate-3
    category: plate
    position: [-0.30, 0.30, 0.010]
    rests_on: plate-2
    material: paper
  - id: plate-4
    category: plate
    position: [-0.30, 0.30, 0.014]
    rests_on: plate-3
    material: paper
  - id: plate-5
    category: plate
    position: [-0.30, 0.30, 0.018]
    rests_on: plate-4
    material: paper
  - id: plate-6
    category: plate
    position: [-0.30, 0.30, 0.022]
    rests_on: plate-5
    material: paper
  - id: napkins-1
    category: pack
    position: [-0.10, 0.30, 0.02]
    contents: napkins
  - id: napkins-2
    category: pack
    position: [-0.10, 0.40, 0.02]
    contents: napkins
  - id: cup-1
    category: cup
    position: [0.05, 0.25, 0.05]
    material: plastic
    color: red
  - id: cup-2
    category: cup
    position: [0.12, 0.25, 0.05]
    material: plastic
    color: red
  - id: cup-3
    category: cup
    position: [0.05, 0.33, 0.05]
    material: plastic
    color: blue
  - id: cup-4
    category: cup
    position: [0.12, 0.33, 0.05]
    material: plastic
    color: blue
  - id: cooler-1
    category: cooler
    position: [0.65, 0.45, 0.18]
  - id: can-1
    category: can
    position: [0.62, 0.45, 0.10]
    in: cooler-1
    contents: soda
  - id: can-2
    category: can
    position: [0.66, 0.45, 0.10]
    in: cooler-1
    contents: soda
  - id: can-3
    category: can
    position: [0.70, 0.45, 0.10]
    in: cooler-1
    contents: soda
  - id: bag-1
    category: bag
    position: [0.25, 0.55, 0.05]
    contents: chips
  - id: tongs-1
    category: tongs
    position: [-0.55, 0.50, 0.01]
