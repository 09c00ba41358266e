name: "r3a-child-crayons"
style: "child"
batch: "reading-r3a"
description: >
  we are doing drawing. there is lots of crayons i counted them there is seven.
  red and yellow and blue and green and two purples and a black one. the black
  one is broken. and three papers and the glue stick. my sister has got the
  sissors in her room so they are not here
requests:
  - text: "a purple crayon"
    targets: ["crayon-5", "crayon-6"]
  - text: "the broken crayon"
    targets: ["crayon-7"]
  - text: "the glue"
    targets: ["glue-1"]
  - text: "can i have a paper"
    targets: ["paper-1", "paper-2", "paper-3"]
  - text: "the yellow one"
    targets: ["crayon-2"]
objects:
  - id: "crayon-1"
    category: "crayon"
    position: [-0.20, 0.30, 0.005]
    color: "red"
  - id: "crayon-2"
    category: "crayon"
    position: [-0.15, 0.32, 0.005]
    color: "yellow"
  - id: "crayon-3"
    category: "crayon"
    position: [-0.10, 0.28, 0.005]
    color: "blue"
  - id: "crayon-4"
    category: "crayon"
    position: [-0.05, 0.33, 0.005]
    color: "green"
  - id: "crayon-5"
    category: "crayon"
    position: [0.00, 0.30, 0.005]
    color: "purple"
  - id: "crayon-6"
    category: "crayon"
    position: [0.05, 0.27, 0.005]
    color: "purple"
  - id: "crayon-7"
    category: "crayon"
    position: [0.10, 0.31, 0.005]
    color: "black"
    state: "broken"
  - id: "paper-1"
    category: "paper"
    position: [-0.30, 0.60, 0.001]
  - id: "paper-2"
    category: "paper"
    position: [0.00, 0.60, 0.001]
  - id: "paper-3"
    category: "paper"
    position: [0.30, 0.60, 0.001]
  - id: "glue-1"
    category: "glue stick"
    position: [0.35, 0.30, 0.02]
