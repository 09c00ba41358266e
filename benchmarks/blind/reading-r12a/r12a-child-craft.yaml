name: r12a-child-craft
batch: "reading-r12a"
style: "child"
description: >
  We did painting today. On the table there is paint in little pots, red and
  yellow and blue, and the blue one got spilled a bit. There is 2 brushes and
  mine is the fat one. My picture is drying, its a cat. And there is the gold
  glitter, dont touch it because it goes EVERYWHERE. Also the scissors that are
  for kids, they are not sharp.
requests:
  - text: the fat brush
    targets: [brush-1]
  - text: pass me a paintbrush
    targets: [brush-1, brush-2]
  - text: the blue paint
    targets: [paintpot-3]
  - text: the picture of the cat
    targets: [picture-1]
  - text: can I have the glue stick
    targets: []
  - text: the scissors
    targets: [scissors-1]
objects:
  - id: paintpot-1
    category: paint pot
    position: [-0.3, 0.5, 0.03]
    color: red
    contents: paint
  - id: paintpot-2
    category: paint pot
    position: [-0.2, 0.5, 0.03]
    color: yellow
    contents: paint
  - id: paintpot-3
    category: paint pot
    position: [-0.1, 0.5, 0.03]
    color: blue
    contents: paint
    state: spilled
  - id: brush-1
    category: paintbrush
    position: [-0.2, 0.3, 0.01]
    size: 2
  - id: brush-2
    category: paintbrush
    position: [-0.12, 0.28, 0.006]
    size: 1
  - id: picture-1
    category: picture
    position: [0.2, 0.35, 0.002]
    subject: cat
    state: drying
  - id: glitter-1
    category: glitter
    position: [0.45, 0.55, 0.04]
    color: gold
  - id: scissors-1
    category: scissors
    position: [0.4, 0.15, 0.008]
    kind: kids
    state: blunt
