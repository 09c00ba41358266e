name: r4a-containers-craft
batch: "reading-r4a"
style: "containers"
description: >
  On the craft table there's a shoebox full of fabric scraps, a glass jar
  holding five paintbrushes, and an old biscuit tin. Inside the biscuit tin is a
  smaller tin with the buttons in it, plus two spools of ribbon, one pink and
  one gold. The tote bag at the back has two balls of yarn in it, a grey one and
  a mustard one. And there's a mug of water for rinsing the brushes, already
  gone cloudy.
requests:
  - text: "a paintbrush"
    targets: [brush-1, brush-2, brush-3, brush-4, brush-5]
  - text: "the buttons"
    targets: [tin-2]
  - text: "the gold ribbon"
    targets: [ribbon-2]
  - text: "the grey yarn"
    targets: [yarn-1]
  - text: "the biscuit tin"
    targets: [tin-1]
  - text: "the mug of water"
    targets: [mug-1]
objects:
  - id: shoebox-1
    category: shoebox
    position: [-0.4, 0.45, 0.06]
    contents: fabric scraps
  - id: jar-1
    category: jar
    position: [-0.1, 0.4, 0.07]
    material: glass
  - id: brush-1
    category: paintbrush
    position: [-0.12, 0.4, 0.13]
    in: jar-1
  - id: brush-2
    category: paintbrush
    position: [-0.11, 0.4, 0.13]
    in: jar-1
  - id: brush-3
    category: paintbrush
    position: [-0.1, 0.4, 0.13]
    in: jar-1
  - id: brush-4
    category: paintbrush
    position: [-0.09, 0.4, 0.13]
    in: jar-1
  - id: brush-5
    category: paintbrush
    position: [-0.08, 0.4, 0.13]
    in: jar-1
  - id: tin-1
    category: tin
    position: [0.2, 0.4, 0.04]
    kind: biscuit
    age: old
    size: 2
  - id: tin-2
    category: tin
    position: [0.17, 0.4, 0.04]
    in: tin-1
    contents: buttons
    size: 1
  - id: ribbon-1
    category: ribbon
    position: [0.23, 0.38, 0.04]
    in: tin-1
    color: pink
  - id: ribbon-2
    category: ribbon
    position: [0.23, 0.43, 0.04]
    in: tin-1
    color: gold
  - id: bag-1
    category: tote bag
    position: [0.4, 0.7, 0.12]
  - id: yarn-1
    category: yarn
    position: [0.38, 0.7, 0.08]
    in: bag-1
    color: grey
  - id: yarn-2
    category: yarn
    position: [0.43, 0.7, 0.08]
    in: bag-1
    color: mustard
  - id: mug-1
    category: mug
    position: [0.0, 0.2, 0.05]
    contents: water
    state: cloudy
