name: r7b-containers-sewing
batch: "reading-r7b"
style: "containers"
description: >
  My sewing box is sitting open on the craft table. Inside it there's a little
  tray with a pincushion, a tape measure and a pair of small scissors in it,
  and next to the tray a zip bag with my thimble inside. Beside the box is an
  old biscuit tin that actually has buttons in it, not biscuits, sorry. And a
  glass jar holding three spools of thread: red, white and black.
requests:
  - text: the white thread
    targets: [spool-2]
  - text: the buttons
    targets: [tin-1]
  - text: pass me the scissors
    targets: [scissors-1]
  - text: my thimble
    targets: [thimble-1]
  - text: a spool of thread
    targets: [spool-1, spool-2, spool-3]
  - text: the sewing box
    targets: [box-1]
objects:
  - id: box-1
    category: sewing box
    position: [-0.20, 0.45, 0.06]
    state: open
  - id: tray-1
    category: tray
    position: [-0.24, 0.45, 0.08]
    in: box-1
  - id: pincushion-1
    category: pincushion
    position: [-0.27, 0.45, 0.10]
    in: tray-1
  - id: tape-measure-1
    category: tape measure
    position: [-0.24, 0.45, 0.095]
    in: tray-1
  - id: scissors-1
    category: scissors
    position: [-0.21, 0.45, 0.09]
    in: tray-1
  - id: bag-1
    category: zip bag
    position: [-0.12, 0.45, 0.04]
    in: box-1
  - id: thimble-1
    category: thimble
    position: [-0.12, 0.45, 0.04]
    in: bag-1
  - id: tin-1
    category: tin
    position: [0.15, 0.45, 0.04]
    kind: biscuit
    contents: buttons
  - id: jar-1
    category: jar
    position: [0.35, 0.40, 0.07]
    material: glass
  - id: spool-1
    category: spool
    position: [0.34, 0.39, 0.04]
    in: jar-1
    color: red
    contents: thread
  - id: spool-2
    category: spool
    position: [0.36, 0.41, 0.04]
    in: jar-1
    color: white
    contents: thread
  - id: spool-3
    category: spool
    position: [0.35, 0.40, 0.09]
    in: jar-1
    color: black
    contents: thread
