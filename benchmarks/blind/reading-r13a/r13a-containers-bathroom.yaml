name: r13a-containers-bathroom
batch: "reading-r13a"
style: "containers"
description: >
  Bathroom counter. A jar of cotton wool at the back. An open wash bag with a
  toothbrush and a tube of toothpaste inside it. A cup holding two razors, one
  blue and one pink. A box of tissues on the right. And a wicker basket with a
  bottle of shampoo, a bottle of conditioner and a small zip pouch in it; the
  pouch has three hair ties inside.
requests:
  - text: "the conditioner"
    targets: [bottle-2]
  - text: "a razor"
    targets: [razor-1, razor-2]
  - text: "the blue razor"
    targets: [razor-1]
  - text: "a hair tie"
    targets: [hair-tie-1, hair-tie-2, hair-tie-3]
  - text: "toothpaste"
    targets: [tube-1]
  - text: "a bottle"
    targets: [bottle-1, bottle-2]
objects:
  - id: jar-1
    category: jar
    position: [-0.10, 0.50, 0.06]
    contents: cotton wool
  - id: bag-1
    category: wash bag
    position: [-0.35, 0.25, 0.05]
    state: open
  - id: toothbrush-1
    category: toothbrush
    position: [-0.37, 0.25, 0.04]
    in: bag-1
  - id: tube-1
    category: tube
    position: [-0.33, 0.25, 0.04]
    in: bag-1
    contents: toothpaste
  - id: cup-1
    category: cup
    position: [0.05, 0.25, 0.05]
  - id: razor-1
    category: razor
    position: [0.04, 0.25, 0.09]
    in: cup-1
    color: blue
  - id: razor-2
    category: razor
    position: [0.06, 0.25, 0.09]
    in: cup-1
    color: pink
  - id: box-1
    category: box
    position: [0.45, 0.35, 0.06]
    contents: tissues
  - id: basket-1
    category: basket
    position: [0.20, 0.50, 0.08]
    material: wicker
  - id: bottle-1
    category: bottle
    position: [0.16, 0.50, 0.11]
    in: basket-1
    contents: shampoo
  - id: bottle-2
    category: bottle
    position: [0.22, 0.50, 0.11]
    in: basket-1
    contents: conditioner
  - id: pouch-1
    category: pouch
    position: [0.27, 0.48, 0.04]
    in: basket-1
    kind: zip pouch
    size: small
  - id: hair-tie-1
    category: hair tie
    position: [0.26, 0.48, 0.04]
    in: pouch-1
  - id: hair-tie-2
    category: hair tie
    position: [0.27, 0.48, 0.04]
    in: pouch-1
  - id: hair-tie-3
    category: hair tie
    position: [0.28, 0.48, 0.04]
    in: pouch-1
