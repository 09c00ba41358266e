name: r8a-rows-grids-spice
batch: "reading-r8a"
style: "rows-grids"
description: >
  The spice jars are lined up in two rows on the kitchen table. Back row, from left to right:
  cumin, paprika, paprika, turmeric. Front row: cinnamon, oregano, chili flakes, and an empty jar
  at the end. The second paprika is missing its lid.
requests:
  - text: the paprika
    targets: [jar-2, jar-3]
  - text: the paprika without a lid
    targets: [jar-3]
  - text: the third jar in the front row
    targets: [jar-7]
  - text: the empty jar
    targets: [jar-8]
  - text: the one at the far left of the back row
    targets: [jar-1]
  - text: have we got nutmeg
    targets: []
objects:
  - {id: jar-1, category: jar, position: [-0.30, 0.60, 0.05], contents: cumin}
  - {id: jar-2, category: jar, position: [-0.10, 0.60, 0.05], contents: paprika}
  - {id: jar-3, category: jar, position: [0.10, 0.60, 0.05], contents: paprika, lid: missing}
  - {id: jar-4, category: jar, position: [0.30, 0.60, 0.05], contents: turmeric}
  - {id: jar-5, category: jar, position: [-0.30, 0.45, 0.05], contents: cinnamon}
  - {id: jar-6, category: jar, position: [-0.10, 0.45, 0.05], contents: oregano}
  - {id: jar-7, category: jar, position: [0.10, 0.45, 0.05], contents: chili flakes}
  - {id: jar-8, category: jar, position: [0.30, 0.45, 0.05], state: empty}
