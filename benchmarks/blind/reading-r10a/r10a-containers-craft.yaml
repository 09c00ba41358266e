name: r10a-containers-craft
batch: "reading-r10a"
style: "containers"
description: >
  Craft table in the spare room. The old biscuit tin has its lid on, but it's really the
  sewing tin: inside are a needle case and three reels of thread, black, white and yellow.
  A jam jar holds four paintbrushes. There's a shoebox full of buttons, a zip bag with two
  glue sticks in it, and a mug of pencils.
requests:
  - text: the yellow thread
    targets: [reel-3]
  - text: a paintbrush
    targets: [brush-1, brush-2, brush-3, brush-4]
  - text: the buttons
    targets: [box-1]
  - text: a glue stick
    targets: [gluestick-1, gluestick-2]
  - text: the sewing tin
    targets: [tin-1]
  - text: needle case
    targets: [case-1]
  - text: pass the mug of pencils
    targets: [mug-1]
objects:
  - id: tin-1
    category: tin
    position: [-0.3, 0.45, 0.04]
    kind: biscuit
  - id: lid-1
    category: lid
    position: [-0.3, 0.45, 0.085]
    rests_on: tin-1
  - id: case-1
    category: needle case
    position: [-0.35, 0.45, 0.02]
    in: tin-1
  - id: reel-1
    category: reel
    position: [-0.28, 0.42, 0.03]
    in: tin-1
    color: black
  - id: reel-2
    category: reel
    position: [-0.25, 0.45, 0.03]
    in: tin-1
    color: white
  - id: reel-3
    category: reel
    position: [-0.28, 0.48, 0.03]
    in: tin-1
    color: yellow
  - id: jar-1
    category: jam jar
    position: [0.0, 0.6, 0.06]
  - id: brush-1
    category: paintbrush
    position: [-0.01, 0.59, 0.12]
    in: jar-1
  - id: brush-2
    category: paintbrush
    position: [0.01, 0.59, 0.12]
    in: jar-1
  - id: brush-3
    category: paintbrush
    position: [-0.01, 0.61, 0.12]
    in: jar-1
  - id: brush-4
    category: paintbrush
    position: [0.01, 0.61, 0.12]
    in: jar-1
  - id: box-1
    category: shoebox
    position: [0.3, 0.55, 0.06]
    contents: buttons
  - id: bag-1
    category: zip bag
    position: [0.1, 0.25, 0.01]
  - id: gluestick-1
    category: glue stick
    position: [0.08, 0.25, 0.015]
    in: bag-1
  - id: gluestick-2
    category: glue stick
    position: [0.12, 0.25, 0.015]
    in: bag-1
  - id: mug-1
    category: mug
    position: [0.4, 0.25, 0.05]
    contents: pencils
