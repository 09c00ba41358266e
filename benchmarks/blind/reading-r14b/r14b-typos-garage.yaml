name: r14b-typos-garage
batch: "reading-r14b"
style: "typos"
description: >-
  On the garage worktable theres an old paint can (blue paint, lid hammerd shut),
  two brushes, one wide and one narow, a roll of duck tape, a pair of pilers, a
  bucket with some rags in it, a box of screws and a drill batery on the
  charger. The wider brush is stiff with dryed paint so dont bother with that
  one.
requests:
  - text: the narrow brush
    targets: [brush-2]
  - text: a paintbrush
    targets: [brush-1, brush-2]
  - text: the duct tape
    targets: [tape-1]
  - text: the pliers
    targets: [pliers-1]
  - text: box of screws
    targets: [box-1]
  - text: the drill battery
    targets: [battery-1]
objects:
  - id: can-1
    category: can
    position: [-0.40, 0.50, 0.08]
    kind: paint
    contents: blue paint
    state: old
    lid: hammered shut
  - id: brush-1
    category: brush
    position: [-0.20, 0.20, 0.01]
    width: wide
    size: 2
    state: stiff
  - id: brush-2
    category: brush
    position: [-0.10, 0.20, 0.01]
    width: narrow
    size: 1
  - id: tape-1
    category: tape
    position: [0.05, 0.35, 0.03]
    kind: duct
  - id: pliers-1
    category: pliers
    position: [0.20, 0.20, 0.01]
  - id: bucket-1
    category: bucket
    position: [0.45, 0.60, 0.12]
    contents: rags
  - id: box-1
    category: box
    position: [0.25, 0.50, 0.03]
    contents: screws
  - id: battery-1
    category: battery
    position: [-0.05, 0.65, 0.04]
    kind: drill
    state: charging
