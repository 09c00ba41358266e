name: r6a-child-craft-table
batch: "reading-r6a"
style: "child"
description: >
  We are doing crafts on the big table. there is glitter glue, a pink one and a gold one. the
  googly eyes are in a bag theres loads and loads. my mask is there but its not finished yet.
  the baby scissors with the green handles. a paper plate that i made into a lion face. and the
  glue stick but it lost its lid
requests:
  - text: "the gold glitter glue"
    targets: [glue-2]
  - text: "some glitter glue"
    targets: [glue-1, glue-2]
  - text: "the googly eyes"
    targets: [bag-1]
  - text: "the lion"
    targets: [plate-1]
  - text: "the scissors"
    targets: [scissors-1]
  - text: "the glue stick"
    targets: [gluestick-1]
objects:
  - id: glue-1
    category: glitter glue
    position: [-0.3, 0.3, 0.06]
    color: pink
  - id: glue-2
    category: glitter glue
    position: [-0.22, 0.3, 0.06]
    color: gold
  - id: bag-1
    category: bag
    position: [0.0, 0.5, 0.01]
    contents: googly eyes
  - id: mask-1
    category: mask
    position: [0.25, 0.45, 0.01]
    state: not finished
  - id: scissors-1
    category: scissors
    position: [0.35, 0.2, 0.005]
    kind: baby
    handle: green
  - id: plate-1
    category: paper plate
    position: [-0.05, 0.2, 0.005]
    picture: lion face
  - id: gluestick-1
    category: glue stick
    position: [0.15, 0.2, 0.015]
    state: no lid
