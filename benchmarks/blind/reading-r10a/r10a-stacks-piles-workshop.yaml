name: r10a-stacks-piles-workshop
batch: "reading-r10a"
style: "stacks-piles"
description: >
  Garage workbench, two stacks at the back and a pile at the front. Left stack is three
  cardboard boxes: the bottom one is the biggest and has XMAS written on it, the middle one
  is taped shut, and the top one is open and empty. Right stack is two plastic crates, blue
  underneath and red on top, with a tin of paint sitting on the red crate. The pile at the
  front is three plywood offcuts, one on another, and a length of dowel laid across the top.
requests:
  - text: the box marked XMAS
    targets: [box-1]
  - text: the empty box
    targets: [box-3]
  - text: the red crate
    targets: [crate-2]
  - text: can I have the paint
    targets: [tin-1]
  - text: a bit of plywood
    targets: [ply-1, ply-2, ply-3]
  - text: the dowel
    targets: [dowel-1]
  - text: the blue crate
    targets: [crate-1]
objects:
  - id: box-1
    category: box
    position: [-0.35, 0.6, 0.15]
    material: cardboard
    label: xmas
    size: 2
  - id: box-2
    category: box
    position: [-0.35, 0.6, 0.38]
    rests_on: box-1
    material: cardboard
    state: taped shut
    size: 1
  - id: box-3
    category: box
    position: [-0.35, 0.6, 0.55]
    rests_on: box-2
    material: cardboard
    state: empty
    lid: open
    size: 1
  - id: crate-1
    category: crate
    position: [0.35, 0.6, 0.1]
    material: plastic
    color: blue
  - id: crate-2
    category: crate
    position: [0.35, 0.6, 0.3]
    rests_on: crate-1
    material: plastic
    color: red
  - id: tin-1
    category: tin
    position: [0.35, 0.6, 0.46]
    rests_on: crate-2
    contents: paint
  - id: ply-1
    category: offcut
    position: [0.0, 0.2, 0.01]
    material: plywood
  - id: ply-2
    category: offcut
    position: [0.0, 0.2, 0.03]
    rests_on: ply-1
    material: plywood
  - id: ply-3
    category: offcut
    position: [0.0, 0.2, 0.05]
    rests_on: ply-2
    material: plywood
  - id: dowel-1
    category: dowel
    position: [0.0, 0.2, 0.065]
    rests_on: ply-3
