name: r12a-containers-craft
batch: "reading-r12a"
style: "containers"
description: >
  The craft table is mostly containers at this point. There's a shoebox
  holding four balls of wool, two red, one cream and one grey, and tucked in
  beside them a little wooden box with my thimble in it. A mason jar of
  buttons. An old biscuit tin with three spools of thread in it, black, white
  and navy; its lid is lying next to it, not on it. And a zip bag with two
  knitting needles inside.
requests:
  - text: where's my thimble
    targets: [thimble-1]
  - text: pass me some red wool
    targets: [wool-1, wool-2]
  - text: the jar of buttons
    targets: [jar-1]
  - text: the white thread
    targets: [spool-2]
  - text: a knitting needle
    targets: [needle-1, needle-2]
  - text: the lid of the tin
    targets: [lid-1]
  - text: a crochet hook
    targets: []
objects:
  - id: shoebox-1
    category: shoebox
    position: [-0.3, 0.45, 0.06]
  - id: wool-1
    category: ball of wool
    position: [-0.36, 0.43, 0.05]
    in: shoebox-1
    color: red
  - id: wool-2
    category: ball of wool
    position: [-0.31, 0.43, 0.05]
    in: shoebox-1
    color: red
  - id: wool-3
    category: ball of wool
    position: [-0.26, 0.43, 0.05]
    in: shoebox-1
    color: cream
  - id: wool-4
    category: ball of wool
    position: [-0.36, 0.48, 0.05]
    in: shoebox-1
    color: grey
  - id: woodbox-1
    category: box
    position: [-0.27, 0.48, 0.04]
    in: shoebox-1
    material: wooden
  - id: thimble-1
    category: thimble
    position: [-0.27, 0.48, 0.04]
    in: woodbox-1
  - id: jar-1
    category: jar
    position: [0.0, 0.55, 0.07]
    kind: mason jar
    contents: buttons
  - id: tin-1
    category: tin
    position: [0.25, 0.4, 0.04]
    kind: biscuit tin
    state: open
  - id: spool-1
    category: spool of thread
    position: [0.22, 0.4, 0.03]
    in: tin-1
    color: black
  - id: spool-2
    category: spool of thread
    position: [0.25, 0.4, 0.03]
    in: tin-1
    color: white
  - id: spool-3
    category: spool of thread
    position: [0.28, 0.4, 0.03]
    in: tin-1
    color: navy
  - id: lid-1
    category: lid
    position: [0.42, 0.4, 0.005]
  - id: bag-1
    category: zip bag
    position: [0.1, 0.15, 0.01]
  - id: needle-1
    category: knitting needle
    position: [0.08, 0.15, 0.01]
    in: bag-1
  - id: needle-2
    category: knitting needle
    position: [0.12, 0.15, 0.01]
    in: bag-1
