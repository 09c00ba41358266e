name: r6b-child-craft-table
batch: "reading-r6b"
style: "child"
description: >
  We are doing crafts!!! There is the glue stick and it has no lid on. There is
  glitter, a pink one and a gold one and the gold one is the best. The scissors
  are blue and they are the baby ones that dont cut good. There is papers in a
  pile, the green one is at the bottom and then yellow and the red one is on
  top. And my painting of a horse, its still wet so DONT touch it. My paintbrush
  is in the jar of water and the water is all brown now yuck.
requests:
  - text: the gold glitter
    targets: [glitter-2]
  - text: some glitter
    targets: [glitter-1, glitter-2]
  - text: the green paper
    targets: [paper-1]
  - text: the paper on top
    targets: [paper-3]
  - text: my paintbrush
    targets: [brush-1]
  - text: the scissors
    targets: [scissors-1]
objects:
  - id: glue-1
    category: glue stick
    position: [-0.40, 0.20, 0.04]
    state: no lid
  - id: glitter-1
    category: glitter
    position: [-0.25, 0.35, 0.04]
    color: pink
  - id: glitter-2
    category: glitter
    position: [-0.20, 0.36, 0.04]
    color: gold
  - id: scissors-1
    category: scissors
    position: [-0.10, 0.12, 0.005]
    color: blue
    kind: baby
  - id: paper-1
    category: paper
    position: [0.05, 0.35, 0.001]
    color: green
  - id: paper-2
    category: paper
    position: [0.05, 0.35, 0.002]
    rests_on: paper-1
    color: yellow
  - id: paper-3
    category: paper
    position: [0.05, 0.35, 0.003]
    rests_on: paper-2
    color: red
  - id: painting-1
    category: painting
    position: [0.30, 0.20, 0.001]
    subject: horse
    state: wet
  - id: jar-1
    category: jar
    position: [0.40, 0.45, 0.06]
    contents: water
    color: brown
  - id: brush-1
    category: paintbrush
    position: [0.40, 0.45, 0.10]
    in: jar-1
