name: r14b-containers-craft
batch: "reading-r14b"
style: "containers"
description: >-
  On the craft table there's an old shoebox with three balls of yarn in it, red,
  grey and cream, and the lid is on the box with a little tin of needles sitting
  on the lid. Beside that is a mason jar full of paintbrushes and a muffin tin
  I use as a bead tray. There are two mugs as well: one holds pencils, and the
  other has the scissors and a glue stick in it.
requests:
  - text: the grey yarn
    targets: [yarn-2]
  - text: a ball of yarn
    targets: [yarn-1, yarn-2, yarn-3]
  - text: the needles
    targets: [tin-1]
  - text: scissors
    targets: [scissors-1]
  - text: the jar of paintbrushes
    targets: [jar-1]
  - text: the glue stick
    targets: [glue-stick-1]
  - text: the mug with the pencils
    targets: [mug-1]
objects:
  - id: box-1
    category: shoebox
    position: [-0.30, 0.50, 0.06]
    state: old
  - id: yarn-1
    category: yarn
    position: [-0.36, 0.50, 0.05]
    in: box-1
    color: red
  - id: yarn-2
    category: yarn
    position: [-0.30, 0.50, 0.05]
    in: box-1
    color: grey
  - id: yarn-3
    category: yarn
    position: [-0.24, 0.50, 0.05]
    in: box-1
    color: cream
  - id: lid-1
    category: lid
    position: [-0.30, 0.50, 0.125]
    rests_on: box-1
  - id: tin-1
    category: tin
    position: [-0.30, 0.50, 0.14]
    rests_on: lid-1
    contents: needles
    size: little
  - id: jar-1
    category: jar
    position: [0.00, 0.55, 0.08]
    kind: mason
    contents: paintbrushes
  - id: muffin-tin-1
    category: muffin tin
    position: [0.25, 0.35, 0.02]
    contents: beads
  - id: mug-1
    category: mug
    position: [0.10, 0.25, 0.05]
    contents: pencils
  - id: mug-2
    category: mug
    position: [0.20, 0.20, 0.05]
  - id: scissors-1
    category: scissors
    position: [0.19, 0.20, 0.08]
    in: mug-2
  - id: glue-stick-1
    category: glue stick
    position: [0.21, 0.20, 0.07]
    in: mug-2
