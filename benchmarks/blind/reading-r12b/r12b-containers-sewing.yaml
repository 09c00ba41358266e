name: r12b-containers-sewing
batch: "reading-r12b"
style: "containers"
description: >
  My sewing stuff is spread over the craft table. There's a wicker basket with
  an old biscuit tin in it, and inside the tin are two spools of thread, one
  black and one white. Next to the basket sits a glass jar full of buttons. A
  pincushion shaped like a tomato. A cardboard box with a pair of scissors and a
  tape measure in it, and a mug with three knitting needles standing up in it.
requests:
  - text: the white thread
    targets: [spool-2]
  - text: a spool of thread
    targets: [spool-1, spool-2]
  - text: pass me the scissors
    targets: [scissors-1]
  - text: I need the buttons
    targets: [jar-1]
  - text: a knitting needle
    targets: [needle-1, needle-2, needle-3]
  - text: the biscuit tin
    targets: [tin-1]
objects:
  - id: basket-1
    category: basket
    position: [-0.35, 0.45, 0.08]
    material: wicker
  - id: tin-1
    category: tin
    position: [-0.35, 0.45, 0.06]
    in: basket-1
    kind: biscuit
    state: old
  - id: spool-1
    category: spool
    position: [-0.37, 0.45, 0.06]
    in: tin-1
    contents: thread
    color: black
  - id: spool-2
    category: spool
    position: [-0.33, 0.45, 0.06]
    in: tin-1
    contents: thread
    color: white
  - id: jar-1
    category: jar
    position: [-0.12, 0.5, 0.07]
    material: glass
    contents: buttons
    state: full
  - id: pincushion-1
    category: pincushion
    position: [0.05, 0.3, 0.03]
    shape: tomato
  - id: box-1
    category: box
    position: [0.3, 0.4, 0.05]
    material: cardboard
  - id: scissors-1
    category: scissors
    position: [0.28, 0.4, 0.02]
    in: box-1
  - id: tape-1
    category: tape measure
    position: [0.33, 0.42, 0.02]
    in: box-1
  - id: mug-1
    category: mug
    position: [0.5, 0.2, 0.05]
  - id: needle-1
    category: knitting needle
    position: [0.49, 0.2, 0.15]
    in: mug-1
  - id: needle-2
    category: knitting needle
    position: [0.5, 0.21, 0.15]
    in: mug-1
  - id: needle-3
    category: knitting needle
    position: [0.51, 0.2, 0.15]
    in: mug-1
