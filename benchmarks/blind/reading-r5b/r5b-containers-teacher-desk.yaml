name: r5b-containers-teacher-desk
batch: "reading-r5b"
style: "containers"
description: >
  On the teacher's desk: a box of chalk, and a pencil pot with five pencils
  standing in it. There's an old shoebox, and inside the shoebox a small tin
  that holds two dice. A lunch bag with an apple in it. A plastic tub of
  paperclips with the lid on.
requests:
  - text: a pencil
    targets: [pencil-1, pencil-2, pencil-3, pencil-4, pencil-5]
  - text: one of the dice
    targets: [die-1, die-2]
  - text: the apple
    targets: [apple-1]
  - text: chalk
    targets: [box-1]
  - text: the little tin
    targets: [tin-1]
  - text: a ruler
    targets: []
objects:
  - {id: box-1, category: box, position: [-0.40, 0.30, 0.03], contents: chalk}
  - {id: pot-1, category: pencil pot, position: [-0.20, 0.45, 0.06]}
  - {id: pencil-1, category: pencil, position: [-0.21, 0.44, 0.10], in: pot-1}
  - {id: pencil-2, category: pencil, position: [-0.19, 0.44, 0.10], in: pot-1}
  - {id: pencil-3, category: pencil, position: [-0.20, 0.46, 0.10], in: pot-1}
  - {id: pencil-4, category: pencil, position: [-0.22, 0.46, 0.10], in: pot-1}
  - {id: pencil-5, category: pencil, position: [-0.18, 0.46, 0.10], in: pot-1}
  - {id: shoebox-1, category: shoebox, position: [0.15, 0.40, 0.06], age: old}
  - {id: tin-1, category: tin, position: [0.15, 0.40, 0.03], in: shoebox-1, size: small}
  - {id: die-1, category: die, position: [0.14, 0.40, 0.02], in: tin-1}
  - {id: die-2, category: die, position: [0.16, 0.40, 0.02], in: tin-1}
  - {id: bag-1, category: lunch bag, position: [0.40, 0.20, 0.08]}
  - {id: apple-1, category: apple, position: [0.40, 0.20, 0.04], in: bag-1}
  - {id: tub-1, category: tub, position: [-0.05, 0.15, 0.03], material: plastic, contents: paperclips, lid: "on"}
