name: r6a-containers-craft-table
batch: "reading-r6a"
style: "containers"
description: >
  Craft table in the spare room. The shoebox holds the knitting: two balls of wool (one red, one
  cream), a pair of knitting needles, and a little tin of buttons. Next to it, a jam jar full of
  paintbrushes. The old biscuit tin has its lid on, but it's really the sewing kit - there's a
  pincushion and a tape measure inside. And a small glass jar of sequins with the lid off; the
  lid's lying beside it.
requests:
  - text: "the red wool"
    targets: [ball-1]
  - text: "a ball of wool"
    targets: [ball-1, ball-2]
  - text: "the buttons"
    targets: [tin-1]
  - text: "the tape measure"
    targets: [tape-1]
  - text: "the sequins"
    targets: [jar-2]
  - text: "a knitting needle"
    targets: [needle-1, needle-2]
  - text: "the lid for the sequin jar"
    targets: [lid-2]
objects:
  - id: box-1
    category: shoebox
    position: [-0.3, 0.45, 0.06]
  - id: ball-1
    category: ball of wool
    position: [-0.35, 0.45, 0.05]
    in: box-1
    color: red
  - id: ball-2
    category: ball of wool
    position: [-0.27, 0.45, 0.05]
    in: box-1
    color: cream
  - id: needle-1
    category: knitting needle
    position: [-0.3, 0.4, 0.02]
    in: box-1
  - id: needle-2
    category: knitting needle
    position: [-0.3, 0.41, 0.02]
    in: box-1
  - id: tin-1
    category: tin
    position: [-0.22, 0.5, 0.03]
    in: box-1
    size: little
    contents: buttons
  - id: jar-1
    category: jar
    position: [-0.05, 0.5, 0.08]
    kind: jam
    contents: paintbrushes
  - id: tin-2
    category: tin
    position: [0.2, 0.5, 0.05]
    kind: biscuit
    age: old
  - id: lid-1
    category: lid
    position: [0.2, 0.5, 0.105]
    rests_on: tin-2
  - id: pincushion-1
    category: pincushion
    position: [0.18, 0.5, 0.03]
    in: tin-2
  - id: tape-1
    category: tape measure
    position: [0.23, 0.5, 0.02]
    in: tin-2
  - id: jar-2
    category: jar
    position: [0.4, 0.25, 0.04]
    material: glass
    size: small
    contents: sequins
    state: lid off
  - id: lid-2
    category: lid
    position: [0.47, 0.25, 0.005]
