name: r12b-digits-picnic
batch: "reading-r12b"
style: "digits"
description: >
  Garden table, set up for the picnic: 4 paper plates in a stack, 2 bottles of
  lemonade (1 already opened), a couple of apples, a pair of sunglasses, 1 bag
  of crisps and 3 napkins.
requests:
  - text: the open lemonade
    targets: [bottle-1]
  - text: pass me a bottle of lemonade
    targets: [bottle-1, bottle-2]
  - text: I need a plate
    targets: [plate-1, plate-2, plate-3, plate-4]
  - text: an apple
    targets: [apple-1, apple-2]
  - text: my sunglasses
    targets: [sunglasses-1]
  - text: chuck me the crisps
    targets: [bag-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.3, 0.3, 0.002]
    material: paper
  - id: plate-2
    category: plate
    position: [-0.3, 0.3, 0.004]
    rests_on: plate-1
    material: paper
  - id: plate-3
    category: plate
    position: [-0.3, 0.3, 0.006]
    rests_on: plate-2
    material: paper
  - id: plate-4
    category: plate
    position: [-0.3, 0.3, 0.008]
    rests_on: plate-3
    material: paper
  - id: bottle-1
    category: bottle
    position: [0.1, 0.5, 0.14]
    contents: lemonade
    state: opened
  - id: bottle-2
    category: bottle
    position: [0.18, 0.52, 0.14]
    contents: lemonade
  - id: apple-1
    category: apple
    position: [0.3, 0.25, 0.04]
  - id: apple-2
    category: apple
    position: [0.36, 0.27, 0.04]
  - id: sunglasses-1
    category: sunglasses
    position: [0.0, 0.15, 0.02]
  - id: bag-1
    category: bag
    position: [-0.1, 0.55, 0.04]
    contents: crisps
  - id: napkin-1
    category: napkin
    position: [-0.5, 0.15, 0.002]
  - id: napkin-2
    category: napkin
    position: [-0.45, 0.2, 0.002]
  - id: napkin-3
    category: napkin
    position: [-0.5, 0.25, 0.002]
