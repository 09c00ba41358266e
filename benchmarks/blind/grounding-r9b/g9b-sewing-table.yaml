name: g9b-sewing-table
batch: "grounding-r9b"
description: >
  A sewing table. There is a Singer sewing machine at the back, a pincushion
  shaped like a tomato full of pins, a spool of white thread and a spool of black
  thread, a seam ripper, and a pair of Fiskars fabric scissors. A tape measure,
  a thimble, a piece of chalk, and a folded piece of denim lie at the front, with
  a tin of butter cookies at the side.
requests:
  - text: thread, either the black or the white
    kind: alternative
    targets: [spool-1, spool-2]
  - text: my fingertip keeps getting poked by the needle
    kind: need
    targets: [thimble-1]
  - text: something pointy to hold this hem in place
    kind: property
    targets: [pins-1]
  - text: I sewed this seam crooked, I need to undo it
    kind: use
    targets: [ripper-1]
  - text: that red tomato thing, pass it
    kind: reference
    targets: [pincushion-1]
  - text: a spool that isn't white
    kind: negation
    targets: [spool-2]
  - text: a snack while I work
    kind: category
    targets: [tin-1]
  - text: the Fiskars, I have to cut the denim
    kind: brand
    targets: [scissors-1]
objects:
  - {id: machine-1, category: sewing machine, brand: singer, position: [0.00, 0.45, 0.15]}
  - {id: pincushion-1, category: pincushion, color: red, kind: tomato, position: [-0.30, 0.25, 0.03]}
  - {id: pins-1, category: pins, in: pincushion-1, position: [-0.30, 0.25, 0.05]}
  - {id: spool-1, category: spool, contents: thread, color: white, position: [-0.15, 0.25, 0.03]}
  - {id: spool-2, category: spool, contents: thread, color: black, position: [-0.10, 0.25, 0.03]}
  - {id: ripper-1, category: seam ripper, position: [0.10, 0.20, 0.01]}
  - {id: scissors-1, category: scissors, brand: fiskars, kind: fabric, position: [0.25, 0.20, 0.01]}
  - {id: tape-1, category: tape measure, position: [-0.25, 0.08, 0.01]}
  - {id: thimble-1, category: thimble, position: [-0.10, 0.08, 0.01]}
  - {id: chalk-1, category: chalk, position: [0.05, 0.08, 0.01]}
  - {id: denim-1, category: fabric, material: denim, position: [0.20, 0.08, 0.02]}
  - {id: tin-1, category: tin, contents: butter cookies, position: [0.45, 0.30, 0.04]}
