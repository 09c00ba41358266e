name: r13a-containers-craft
batch: "reading-r13a"
style: "containers"
description: >
  My craft table has an old biscuit tin full of buttons and a jar of beads next
  to it. The pencil case is unzipped with three felt tips in it, black, red and
  green. There's a cardboard box, and inside that a little tin, and inside the
  little tin my silver thimble. Two balls of wool, one grey and one mustard, are
  in the basket at the front.
requests:
  - text: "the thimble"
    targets: [thimble-1]
  - text: "the buttons"
    targets: [tin-1]
  - text: "a felt tip"
    targets: [pen-1, pen-2, pen-3]
  - text: "the green pen"
    targets: [pen-3]
  - text: "a ball of wool"
    targets: [ball-1, ball-2]
  - text: "the beads"
    targets: [jar-1]
  - text: "a tin"
    targets: [tin-1, tin-2]
objects:
  - id: tin-1
    category: tin
    position: [-0.35, 0.50, 0.05]
    kind: biscuit tin
    contents: buttons
    state: old
  - id: jar-1
    category: jar
    position: [-0.15, 0.50, 0.05]
    contents: beads
  - id: case-1
    category: pencil case
    position: [0.15, 0.30, 0.03]
    state: unzipped
  - id: pen-1
    category: pen
    position: [0.13, 0.30, 0.03]
    in: case-1
    kind: felt tip
    color: black
  - id: pen-2
    category: pen
    position: [0.15, 0.30, 0.03]
    in: case-1
    kind: felt tip
    color: red
  - id: pen-3
    category: pen
    position: [0.17, 0.30, 0.03]
    in: case-1
    kind: felt tip
    color: green
  - id: box-1
    category: box
    position: [0.40, 0.55, 0.08]
    material: cardboard
  - id: tin-2
    category: tin
    position: [0.40, 0.55, 0.03]
    in: box-1
    size: little
  - id: thimble-1
    category: thimble
    position: [0.40, 0.55, 0.03]
    in: tin-2
    color: silver
  - id: basket-1
    category: basket
    position: [0.00, 0.15, 0.06]
  - id: ball-1
    category: ball
    position: [-0.04, 0.15, 0.07]
    in: basket-1
    material: wool
    color: grey
  - id: ball-2
    category: ball
    position: [0.04, 0.15, 0.07]
    in: basket-1
    material: wool
    color: mustard
