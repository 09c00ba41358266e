name: r10a-containers-bathroom
batch: "reading-r10a"
style: "containers"
description: >
  Bathroom counter. A wash bag, unzipped, with a razor and a small tube of toothpaste in it,
  plus a little pouch inside the wash bag that holds a lipstick. A cup with two toothbrushes
  in it, one green and one purple. A box of tissues, a jar of cotton buds, and a wicker
  basket with three rolled-up towels and a bottle of shampoo tucked in among them.
requests:
  - text: my lipstick
    targets: [lipstick-1]
  - text: the green toothbrush
    targets: [toothbrush-1]
  - text: a towel
    targets: [towel-1, towel-2, towel-3]
  - text: the shampoo
    targets: [bottle-1]
  - text: razor
    targets: [razor-1]
  - text: pass the tissues
    targets: [box-1]
  - text: the nail clippers
    targets: []
objects:
  - id: washbag-1
    category: wash bag
    position: [-0.35, 0.4, 0.06]
    state: unzipped
  - id: razor-1
    category: razor
    position: [-0.39, 0.4, 0.04]
    in: washbag-1
  - id: tube-1
    category: tube
    position: [-0.33, 0.38, 0.03]
    in: washbag-1
    contents: toothpaste
  - id: pouch-1
    category: pouch
    position: [-0.3, 0.43, 0.04]
    in: washbag-1
  - id: lipstick-1
    category: lipstick
    position: [-0.3, 0.43, 0.04]
    in: pouch-1
  - id: cup-1
    category: cup
    position: [-0.05, 0.5, 0.05]
  - id: toothbrush-1
    category: toothbrush
    position: [-0.06, 0.5, 0.1]
    in: cup-1
    color: green
  - id: toothbrush-2
    category: toothbrush
    position: [-0.04, 0.5, 0.1]
    in: cup-1
    color: purple
  - id: box-1
    category: box
    position: [0.15, 0.6, 0.06]
    contents: tissues
  - id: jar-1
    category: jar
    position: [0.15, 0.3, 0.05]
    contents: cotton buds
  - id: basket-1
    category: basket
    position: [0.4, 0.45, 0.1]
    material: wicker
  - id: towel-1
    category: towel
    position: [0.36, 0.42, 0.08]
    in: basket-1
    state: rolled-up
  - id: towel-2
    category: towel
    position: [0.4, 0.42, 0.08]
    in: basket-1
    state: rolled-up
  - id: towel-3
    category: towel
    position: [0.44, 0.42, 0.08]
    in: basket-1
    state: rolled-up
  - id: bottle-1
    category: bottle
    position: [0.4, 0.5, 0.1]
    in: basket-1
    contents: shampoo
