name: r4a-operator-notes-workshop
batch: "reading-r4a"
style: "operator-notes"
description: >
  Workbench. Front row, left to right: claw hammer; 3 screwdrivers side by side
  (flathead, Phillips, small flathead); tape measure. Pencil directly behind the
  tape measure. Back row, left to right: cordless drill lying on its side,
  battery attached, safety glasses resting on top of the drill; small cardboard
  box of wood screws, lid open; can of WD-40 at far right.
requests:
  - text: "the Phillips screwdriver"
    targets: [screwdriver-2]
  - text: "a flathead"
    targets: [screwdriver-1, screwdriver-3]
  - text: "bring me the drill"
    targets: [drill-1]
  - text: "the box of screws"
    targets: [box-1]
  - text: "the thing at the far right of the back row"
    targets: [can-1]
  - text: "any screwdriver"
    targets: [screwdriver-1, screwdriver-2, screwdriver-3]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.5, 0.2, 0.02]
    kind: claw
  - id: screwdriver-1
    category: screwdriver
    position: [-0.3, 0.2, 0.015]
    kind: flathead
    size: 2
  - id: screwdriver-2
    category: screwdriver
    position: [-0.25, 0.2, 0.015]
    kind: phillips
  - id: screwdriver-3
    category: screwdriver
    position: [-0.2, 0.2, 0.015]
    kind: flathead
    size: 1
  - id: tape-1
    category: tape measure
    position: [0.1, 0.2, 0.03]
  - id: pencil-1
    category: pencil
    position: [0.1, 0.3, 0.005]
  - id: drill-1
    category: drill
    position: [-0.3, 0.6, 0.06]
    kind: cordless
    state: lying on its side
  - id: glasses-1
    category: safety glasses
    position: [-0.3, 0.6, 0.13]
    rests_on: drill-1
  - id: box-1
    category: box
    position: [0.1, 0.6, 0.03]
    material: cardboard
    contents: wood screws
    state: open
  - id: can-1
    category: can
    position: [0.5, 0.6, 0.1]
    brand: wd-40
