name: r12b-rows-grids-spice
batch: "reading-r12b"
style: "rows-grids"
description: >
  Spice jars in two rows at the back of the counter. Back row, left to right:
  cumin, paprika, paprika, cinnamon. Front row, left to right: oregano, salt,
  chilli flakes. The second paprika is nearly empty. There's a mortar at the
  right end with the pestle sitting in it.
requests:
  - text: the paprika
    targets: [jar-b2, jar-b3]
  - text: the paprika that's nearly empty
    targets: [jar-b3]
  - text: the third jar in the front row
    targets: [jar-f3]
  - text: the first jar in the back row
    targets: [jar-b1]
  - text: pass the cinnamon
    targets: [jar-b4]
  - text: the pestle
    targets: [pestle-1]
objects:
  - id: jar-b1
    category: jar
    position: [-0.21, 0.7, 0.05]
    contents: cumin
  - id: jar-b2
    category: jar
    position: [-0.14, 0.7, 0.05]
    contents: paprika
  - id: jar-b3
    category: jar
    position: [-0.07, 0.7, 0.05]
    contents: paprika
    state: nearly empty
  - id: jar-b4
    category: jar
    position: [0.0, 0.7, 0.05]
    contents: cinnamon
  - id: jar-f1
    category: jar
    position: [-0.21, 0.62, 0.05]
    contents: oregano
  - id: jar-f2
    category: jar
    position: [-0.14, 0.62, 0.05]
    contents: salt
  - id: jar-f3
    category: jar
    position: [-0.07, 0.62, 0.05]
    contents: chilli flakes
  - id: mortar-1
    category: mortar
    position: [0.15, 0.66, 0.04]
  - id: pestle-1
    category: pestle
    position: [0.15, 0.66, 0.07]
    in: mortar-1
