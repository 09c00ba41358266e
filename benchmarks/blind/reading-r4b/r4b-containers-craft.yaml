name: r4b-containers-craft
batch: "reading-r4b"
style: "containers"
description: >
  Craft table: a shoebox full of ribbon, with a smaller tin of buttons tucked inside
  it; a glass jar with three paintbrushes standing up in it; a cup of murky water
  for rinsing; a zip bag holding two glue sticks and a pencil sharpener; and a
  paper tray of loose beads, red and silver, far too many to count.
requests:
  - text: a paintbrush
    targets: [brush-1, brush-2, brush-3]
  - text: the buttons
    targets: [tin-1]
  - text: a glue stick
    targets: [glue-stick-1, glue-stick-2]
  - text: the sharpener
    targets: [sharpener-1]
  - text: the box with the ribbon
    targets: [box-1]
  - text: the beads
    targets: [tray-1]
  - text: the glass jar
    targets: [jar-1]
objects:
  - {id: box-1, category: shoebox, contents: ribbon, position: [-0.35, 0.55, 0.06]}
  - {id: tin-1, category: tin, contents: buttons, in: box-1, position: [-0.33, 0.55, 0.05]}
  - {id: jar-1, category: jar, material: glass, position: [0.0, 0.55, 0.06]}
  - {id: brush-1, category: paintbrush, in: jar-1, position: [-0.01, 0.55, 0.12]}
  - {id: brush-2, category: paintbrush, in: jar-1, position: [0.01, 0.56, 0.12]}
  - {id: brush-3, category: paintbrush, in: jar-1, position: [0.0, 0.54, 0.12]}
  - {id: cup-1, category: cup, contents: murky water, position: [0.15, 0.40, 0.05]}
  - {id: bag-1, category: bag, kind: zip, position: [0.35, 0.30, 0.015]}
  - {id: glue-stick-1, category: glue stick, in: bag-1, position: [0.33, 0.30, 0.015]}
  - {id: glue-stick-2, category: glue stick, in: bag-1, position: [0.36, 0.30, 0.015]}
  - {id: sharpener-1, category: pencil sharpener, in: bag-1, position: [0.39, 0.31, 0.015]}
  - {id: tray-1, category: tray, material: paper, contents: beads, position: [-0.10, 0.20, 0.01]}
