name: r9a-rows-grids-spices
batch: "reading-r9a"
style: "rows-grids"
description: >
  Spice jars set out in a grid, two rows of three. The front row has red lids and the back row has black
  lids. Front row left to right: paprika, chilli, cumin. Back row left to right: oregano, basil, thyme.
  The cumin jar is nearly empty. A measuring spoon lies to the right of the grid.
requests:
  - text: the paprika
    targets: [jar-1]
  - text: a jar with a black lid
    targets: [jar-4, jar-5, jar-6]
  - text: the jar behind the chilli
    targets: [jar-5]
  - text: the nearly empty jar
    targets: [jar-3]
  - text: the back right jar
    targets: [jar-6]
  - text: the measuring spoon
    targets: [spoon-1]
objects:
  - id: jar-1
    category: spice jar
    position: [-0.10, 0.20, 0.05]
    contents: paprika
    lid: red
  - id: jar-2
    category: spice jar
    position: [0.0, 0.20, 0.05]
    contents: chilli
    lid: red
  - id: jar-3
    category: spice jar
    position: [0.10, 0.20, 0.05]
    contents: cumin
    lid: red
    state: nearly empty
  - id: jar-4
    category: spice jar
    position: [-0.10, 0.30, 0.05]
    contents: oregano
    lid: black
  - id: jar-5
    category: spice jar
    position: [0.0, 0.30, 0.05]
    contents: basil
    lid: black
  - id: jar-6
    category: spice jar
    position: [0.10, 0.30, 0.05]
    contents: thyme
    lid: black
  - id: spoon-1
    category: measuring spoon
    position: [0.25, 0.25, 0.01]
