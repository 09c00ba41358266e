name: r4a-rows-grids-spices
batch: "reading-r4a"
style: "rows-grids"
description: >
  Along the back of the counter there's a row of six spice jars, all the same
  size. From left to right: paprika, cumin, cinnamon, cumin again, oregano,
  chilli flakes. The second cumin is nearly empty. In front of them is a line of
  three wooden spoons, and the middle one is burned at the tip.
requests:
  - text: "the cumin"
    targets: [jar-2, jar-4]
  - text: "the fourth jar from the left"
    targets: [jar-4]
  - text: "the jar on the far right"
    targets: [jar-6]
  - text: "cinnamon"
    targets: [jar-3]
  - text: "the burned spoon"
    targets: [spoon-2]
  - text: "a wooden spoon"
    targets: [spoon-1, spoon-2, spoon-3]
  - text: "the third jar from the right"
    targets: [jar-4]
objects:
  - id: jar-1
    category: jar
    position: [-0.35, 0.6, 0.05]
    contents: paprika
  - id: jar-2
    category: jar
    position: [-0.21, 0.6, 0.05]
    contents: cumin
  - id: jar-3
    category: jar
    position: [-0.07, 0.6, 0.05]
    contents: cinnamon
  - id: jar-4
    category: jar
    position: [0.07, 0.6, 0.05]
    contents: cumin
    state: nearly empty
  - id: jar-5
    category: jar
    position: [0.21, 0.6, 0.05]
    contents: oregano
  - id: jar-6
    category: jar
    position: [0.35, 0.6, 0.05]
    contents: chilli flakes
  - id: spoon-1
    category: wooden spoon
    position: [-0.1, 0.35, 0.01]
  - id: spoon-2
    category: wooden spoon
    position: [0.0, 0.35, 0.01]
    state: burned
  - id: spoon-3
    category: wooden spoon
    position: [0.1, 0.35, 0.01]
