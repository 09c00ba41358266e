name: r4b-rows-grids-spices
batch: "reading-r4b"
style: "rows-grids"
description: >
  Six spice jars in a row along the back of the counter, from left to right: cumin,
  paprika, paprika again (that's the newer one), turmeric, cinnamon, and one with
  no label. The third one has a cracked lid. In front of them is a second row of
  three little tins, all the same, silver.
requests:
  - text: the paprika
    targets: [jar-2, jar-3]
  - text: the newer paprika
    targets: [jar-3]
  - text: the fourth jar from the left
    targets: [jar-4]
  - text: the one with the cracked lid
    targets: [jar-3]
  - text: the jar with no label
    targets: [jar-6]
  - text: one of the silver tins
    targets: [tin-1, tin-2, tin-3]
  - text: cinnamon
    targets: [jar-5]
objects:
  - {id: jar-1, category: jar, contents: cumin, position: [-0.50, 0.70, 0.05]}
  - {id: jar-2, category: jar, contents: paprika, position: [-0.30, 0.70, 0.05]}
  - {id: jar-3, category: jar, contents: paprika, age: newer, lid: cracked, position: [-0.10, 0.70, 0.05]}
  - {id: jar-4, category: jar, contents: turmeric, position: [0.10, 0.70, 0.05]}
  - {id: jar-5, category: jar, contents: cinnamon, position: [0.30, 0.70, 0.05]}
  - {id: jar-6, category: jar, label: none, position: [0.50, 0.70, 0.05]}
  - {id: tin-1, category: tin, color: silver, size: little, position: [-0.20, 0.55, 0.03]}
  - {id: tin-2, category: tin, color: silver, size: little, position: [0.0, 0.55, 0.03]}
  - {id: tin-3, category: tin, color: silver, size: little, position: [0.20, 0.55, 0.03]}
