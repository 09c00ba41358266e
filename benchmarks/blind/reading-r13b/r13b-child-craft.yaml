name: r13b-child-craft
batch: "reading-r13b"
style: "child"
description: >
  We did crafts!! On the table theres a glue stick and glitter, pink glitter and
  gold glitter. theres the scissors, the safe ones with blue handles. And a pile of
  paper, four papers I think, the bottom one is yellow and the top one is purple. I
  made a card for Granny and its on top of the paper pile so nobody squashes it.
  And a box of pom poms, loads and loads of them.
requests:
  - text: the gold glitter
    targets: [glitter-2]
  - text: can I have the glitter
    targets: [glitter-1, glitter-2]
  - text: the scissors
    targets: [scissors-1]
  - text: the purple paper
    targets: [paper-4]
  - text: Granny's card
    targets: [card-1]
  - text: a piece of paper
    targets: [paper-1, paper-2, paper-3, paper-4]
  - text: the pom poms
    targets: [box-1]
objects:
  - id: glue-1
    category: glue stick
    position: [-0.40, 0.25, 0.02]
  - id: glitter-1
    category: glitter
    position: [-0.25, 0.30, 0.04]
    color: pink
  - id: glitter-2
    category: glitter
    position: [-0.18, 0.30, 0.04]
    color: gold
  - id: scissors-1
    category: scissors
    position: [-0.05, 0.15, 0.01]
    handle: blue
    kind: safe
  - id: paper-1
    category: paper
    position: [0.20, 0.35, 0.001]
    color: yellow
  - id: paper-2
    category: paper
    position: [0.20, 0.35, 0.002]
    rests_on: paper-1
  - id: paper-3
    category: paper
    position: [0.20, 0.35, 0.003]
    rests_on: paper-2
  - id: paper-4
    category: paper
    position: [0.20, 0.35, 0.004]
    rests_on: paper-3
    color: purple
  - id: card-1
    category: card
    position: [0.20, 0.35, 0.006]
    rests_on: paper-4
    for: granny
  - id: box-1
    category: box
    position: [0.45, 0.50, 0.04]
    contents: pom poms
