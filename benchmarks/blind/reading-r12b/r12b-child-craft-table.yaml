name: r12b-child-craft-table
batch: "reading-r12b"
style: "child"
description: >
  we are making cards at the craft table for grandma. there is glitter pots,
  pink and gold and purple, the gold is the best one. the glue stick has no lid
  on because i lost it. theres scissors that are for kids they are orange. theres
  a pile of paper, the top one is yellow and under it is blue and then white at
  the bottom. and a sparkly pom pom and two googly eyes i did not stick on yet.
requests:
  - text: the gold glitter
    targets: [pot-2]
  - text: some glitter
    targets: [pot-1, pot-2, pot-3]
  - text: the blue paper
    targets: [paper-2]
  - text: a googly eye
    targets: [eye-1, eye-2]
  - text: pass the glue
    targets: [glue-1]
  - text: the scissors
    targets: [scissors-1]
objects:
  - id: pot-1
    category: pot
    position: [-0.35, 0.5, 0.03]
    contents: glitter
    color: pink
  - id: pot-2
    category: pot
    position: [-0.28, 0.5, 0.03]
    contents: glitter
    color: gold
  - id: pot-3
    category: pot
    position: [-0.21, 0.5, 0.03]
    contents: glitter
    color: purple
  - id: glue-1
    category: glue stick
    position: [0.1, 0.4, 0.015]
    state: no lid
  - id: scissors-1
    category: scissors
    position: [0.3, 0.25, 0.01]
    color: orange
    kind: kids
  - id: paper-1
    category: paper
    position: [0.0, 0.2, 0.001]
    color: white
  - id: paper-2
    category: paper
    position: [0.0, 0.2, 0.002]
    rests_on: paper-1
    color: blue
  - id: paper-3
    category: paper
    position: [0.0, 0.2, 0.003]
    rests_on: paper-2
    color: yellow
  - id: pompom-1
    category: pom pom
    position: [0.25, 0.5, 0.015]
    state: sparkly
  - id: eye-1
    category: googly eye
    position: [0.35, 0.45, 0.003]
  - id: eye-2
    category: googly eye
    position: [0.37, 0.47, 0.003]
