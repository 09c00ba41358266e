name: r11a-containers-craft
batch: "reading-r11a"
style: "containers"
description: >
  Sewing corner of the craft table. There's an old biscuit tin that holds buttons now;
  its lid is off and lying beside it. Inside the tin, in among the buttons, is a little
  plastic box of pins. A mug full of coloured pencils. A basket with three balls of wool
  in it, one grey, one mustard, one cream. A pincushion shaped like a tomato, and a
  spool of black thread sitting in a saucer.
requests:
  - text: "the pins"
    targets: [box-1]
  - text: "the button tin"
    targets: [tin-1]
  - text: "the grey wool"
    targets: [wool-1]
  - text: "a ball of wool"
    targets: [wool-1, wool-2, wool-3]
  - text: "the black thread"
    targets: [spool-1]
  - text: "the coloured pencils"
    targets: [mug-1]
  - text: "the lid of the tin"
    targets: [lid-1]
objects:
  - id: tin-1
    category: tin
    position: [-0.3, 0.4, 0.04]
    kind: biscuit
    contents: buttons
  - id: lid-1
    category: lid
    position: [-0.1, 0.4, 0.005]
  - id: box-1
    category: box
    position: [-0.3, 0.4, 0.05]
    in: tin-1
    material: plastic
    size: little
    contents: pins
  - id: mug-1
    category: mug
    position: [0.1, 0.6, 0.05]
    contents: coloured pencils
  - id: basket-1
    category: basket
    position: [0.35, 0.5, 0.08]
  - id: wool-1
    category: ball of wool
    position: [0.31, 0.48, 0.08]
    in: basket-1
    color: grey
  - id: wool-2
    category: ball of wool
    position: [0.38, 0.48, 0.08]
    in: basket-1
    color: mustard
  - id: wool-3
    category: ball of wool
    position: [0.35, 0.54, 0.1]
    in: basket-1
    color: cream
  - id: pincushion-1
    category: pincushion
    position: [0.1, 0.25, 0.03]
    shape: tomato
  - id: saucer-1
    category: saucer
    position: [0.35, 0.2, 0.01]
  - id: spool-1
    category: spool
    position: [0.35, 0.2, 0.03]
    in: saucer-1
    contents: thread
    color: black
