name: r14b-rows-grids-spices
batch: "reading-r14b"
style: "rows-grids"
description: >-
  The spice jars are lined up in two rows along the back of the kitchen counter.
  Back row, from left to right: cinnamon, cumin, paprika, paprika, oregano. The
  front row has four: salt, black pepper, chili flakes, and one jar with no
  label at all. The second paprika is nearly empty. A wooden spoon is lying in
  front of the rows.
requests:
  - text: the paprika
    targets: [jar-3, jar-4]
  - text: the paprika that's almost out
    targets: [jar-4]
  - text: the third jar in the front row
    targets: [jar-8]
  - text: the jar without a label
    targets: [jar-9]
  - text: cumin
    targets: [jar-2]
  - text: the garlic powder
    targets: []
  - text: the jar at the far left of the back row
    targets: [jar-1]
objects:
  - id: jar-1
    category: jar
    position: [-0.24, 0.70, 0.05]
    contents: cinnamon
  - id: jar-2
    category: jar
    position: [-0.12, 0.70, 0.05]
    contents: cumin
  - id: jar-3
    category: jar
    position: [0.00, 0.70, 0.05]
    contents: paprika
  - id: jar-4
    category: jar
    position: [0.12, 0.70, 0.05]
    contents: paprika
    state: nearly empty
  - id: jar-5
    category: jar
    position: [0.24, 0.70, 0.05]
    contents: oregano
  - id: jar-6
    category: jar
    position: [-0.18, 0.60, 0.05]
    contents: salt
  - id: jar-7
    category: jar
    position: [-0.06, 0.60, 0.05]
    contents: black pepper
  - id: jar-8
    category: jar
    position: [0.06, 0.60, 0.05]
    contents: chili flakes
  - id: jar-9
    category: jar
    position: [0.18, 0.60, 0.05]
    label: none
  - id: spoon-1
    category: spoon
    position: [0.00, 0.45, 0.01]
    material: wooden
