name: r14b-child-craft-table
batch: "reading-r14b"
style: "child"
description: >-
  On the craft table there is glitter glue and its purple and there is also a
  pink one. I made a crown out of paper its yellow with stars on it!!! There is
  five crayons in a cup and the red one is broke. My scissors are the ones with
  green handles and my brothers scissors are blue. The glue stick doesnt have a
  lid anymore because Sam lost it. There is a pile of papers, three, the top one
  is orange and the other ones are white.
requests:
  - text: the broken crayon
    targets: [crayon-1]
  - text: can I have a crayon
    targets: [crayon-1, crayon-2, crayon-3, crayon-4, crayon-5]
  - text: the scissors with the green handles
    targets: [scissors-1]
  - text: the orange paper
    targets: [paper-3]
  - text: a white piece of paper
    targets: [paper-1, paper-2]
  - text: the pink glitter glue
    targets: [glitter-glue-2]
  - text: give me the crown
    targets: [crown-1]
objects:
  - id: glitter-glue-1
    category: glitter glue
    position: [-0.30, 0.40, 0.04]
    color: purple
  - id: glitter-glue-2
    category: glitter glue
    position: [-0.22, 0.42, 0.04]
    color: pink
  - id: crown-1
    category: crown
    position: [0.10, 0.30, 0.05]
    material: paper
    color: yellow
    pattern: stars
  - id: cup-1
    category: cup
    position: [0.35, 0.55, 0.05]
  - id: crayon-1
    category: crayon
    position: [0.34, 0.55, 0.08]
    in: cup-1
    color: red
    state: broken
  - id: crayon-2
    category: crayon
    position: [0.36, 0.55, 0.08]
    in: cup-1
  - id: crayon-3
    category: crayon
    position: [0.35, 0.56, 0.08]
    in: cup-1
  - id: crayon-4
    category: crayon
    position: [0.35, 0.54, 0.08]
    in: cup-1
  - id: crayon-5
    category: crayon
    position: [0.36, 0.56, 0.08]
    in: cup-1
  - id: scissors-1
    category: scissors
    position: [-0.10, 0.15, 0.01]
    handle: green
    owner: me
  - id: scissors-2
    category: scissors
    position: [0.05, 0.12, 0.01]
    handle: blue
    owner: brother
  - id: glue-stick-1
    category: glue stick
    position: [0.25, 0.20, 0.02]
    state: no lid
  - id: paper-1
    category: paper
    position: [-0.35, 0.15, 0.001]
    color: white
  - id: paper-2
    category: paper
    position: [-0.35, 0.15, 0.002]
    rests_on: paper-1
    color: white
  - id: paper-3
    category: paper
    position: [-0.35, 0.15, 0.003]
    rests_on: paper-2
    color: orange
