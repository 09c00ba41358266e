name: r13b-rows-grids-kitchen
batch: "reading-r13b"
style: "rows-grids"
description: >
  Along the back edge of the worktop there's a row of six spice jars. From left to
  right: paprika, cumin, cumin again, oregano, cinnamon, and one that's empty. The
  third one has a cracked lid. In front of them are three mugs in a line, left to
  right red, red, blue, and the middle one has a chip out of the rim.
requests:
  - text: the cumin
    targets: [jar-2, jar-3]
  - text: the third jar from the left
    targets: [jar-3]
  - text: the empty jar
    targets: [jar-6]
  - text: a red mug
    targets: [mug-1, mug-2]
  - text: the chipped mug
    targets: [mug-2]
  - text: pass me the paprika
    targets: [jar-1]
  - text: the mug on the far right
    targets: [mug-3]
objects:
  - id: jar-1
    category: spice jar
    position: [-0.50, 0.60, 0.05]
    contents: paprika
  - id: jar-2
    category: spice jar
    position: [-0.40, 0.60, 0.05]
    contents: cumin
  - id: jar-3
    category: spice jar
    position: [-0.30, 0.60, 0.05]
    contents: cumin
    lid: cracked
  - id: jar-4
    category: spice jar
    position: [-0.20, 0.60, 0.05]
    contents: oregano
  - id: jar-5
    category: spice jar
    position: [-0.10, 0.60, 0.05]
    contents: cinnamon
  - id: jar-6
    category: spice jar
    position: [0.00, 0.60, 0.05]
    state: empty
  - id: mug-1
    category: mug
    position: [-0.35, 0.35, 0.05]
    color: red
  - id: mug-2
    category: mug
    position: [-0.20, 0.35, 0.05]
    color: red
    state: chipped
  - id: mug-3
    category: mug
    position: [-0.05, 0.35, 0.05]
    color: blue
