name: r13a-rows-grids-sweetshop
batch: "reading-r13a"
style: "rows-grids"
description: >
  Sweet shop counter. Along the back there's a row of six glass jars, from left
  to right: lemon drops, lemon drops, humbugs, cola bottles, strawberry laces,
  humbugs. The fourth jar has a chipped lid. In front of the jars is a line of
  four paper bags already filled; the first and last are striped, the two in the
  middle are plain. The scale sits at the right end of the counter.
requests:
  - text: "a jar of humbugs"
    targets: [jar-3, jar-6]
  - text: "the jar with the chipped lid"
    targets: [jar-4]
  - text: "a striped bag"
    targets: [bag-1, bag-4]
  - text: "the strawberry laces"
    targets: [jar-5]
  - text: "the second jar from the right"
    targets: [jar-5]
  - text: "lemon drops"
    targets: [jar-1, jar-2]
  - text: "the scale"
    targets: [scale-1]
objects:
  - id: jar-1
    category: jar
    position: [-0.50, 0.60, 0.10]
    material: glass
    contents: lemon drops
  - id: jar-2
    category: jar
    position: [-0.32, 0.60, 0.10]
    material: glass
    contents: lemon drops
  - id: jar-3
    category: jar
    position: [-0.14, 0.60, 0.10]
    material: glass
    contents: humbugs
  - id: jar-4
    category: jar
    position: [0.04, 0.60, 0.10]
    material: glass
    contents: cola bottles
    lid: chipped
  - id: jar-5
    category: jar
    position: [0.22, 0.60, 0.10]
    material: glass
    contents: strawberry laces
  - id: jar-6
    category: jar
    position: [0.40, 0.60, 0.10]
    material: glass
    contents: humbugs
  - id: bag-1
    category: bag
    position: [-0.36, 0.30, 0.05]
    material: paper
    pattern: striped
    state: filled
  - id: bag-2
    category: bag
    position: [-0.18, 0.30, 0.05]
    material: paper
    pattern: plain
    state: filled
  - id: bag-3
    category: bag
    position: [0.00, 0.30, 0.05]
    material: paper
    pattern: plain
    state: filled
  - id: bag-4
    category: bag
    position: [0.18, 0.30, 0.05]
    material: paper
    pattern: striped
    state: filled
  - id: scale-1
    category: scale
    position: [0.60, 0.35, 0.06]
