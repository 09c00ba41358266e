name: r6a-rows-grids-spices
batch: "reading-r6a"
style: "rows-grids"
description: >
  Spice jars lined up in two rows on the kitchen counter. Back row, from left to right: cumin,
  paprika, oregano, cinnamon. Front row: salt, pepper, chilli flakes. All the lids are black except
  the chilli one, which is red. The paprika's nearly empty. Mortar and pestle at the far right end,
  pestle sitting in the mortar.
requests:
  - text: "the paprika"
    targets: [jar-2]
  - text: "the jar with the red lid"
    targets: [jar-7]
  - text: "the second jar in the front row"
    targets: [jar-6]
  - text: "the last jar in the back row"
    targets: [jar-4]
  - text: "a jar with a black lid"
    targets: [jar-1, jar-2, jar-3, jar-4, jar-5, jar-6]
  - text: "the pestle"
    targets: [pestle-1]
  - text: "the nutmeg"
    targets: []
objects:
  - id: jar-1
    category: jar
    position: [-0.3, 0.5, 0.05]
    contents: cumin
    lid_color: black
  - id: jar-2
    category: jar
    position: [-0.2, 0.5, 0.05]
    contents: paprika
    lid_color: black
    state: nearly empty
  - id: jar-3
    category: jar
    position: [-0.1, 0.5, 0.05]
    contents: oregano
    lid_color: black
  - id: jar-4
    category: jar
    position: [0.0, 0.5, 0.05]
    contents: cinnamon
    lid_color: black
  - id: jar-5
    category: jar
    position: [-0.3, 0.35, 0.05]
    contents: salt
    lid_color: black
  - id: jar-6
    category: jar
    position: [-0.2, 0.35, 0.05]
    contents: pepper
    lid_color: black
  - id: jar-7
    category: jar
    position: [-0.1, 0.35, 0.05]
    contents: chilli flakes
    lid_color: red
  - id: mortar-1
    category: mortar
    position: [0.35, 0.45, 0.04]
  - id: pestle-1
    category: pestle
    position: [0.35, 0.45, 0.07]
    in: mortar-1
