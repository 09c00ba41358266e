name: "r2-typos-craft-mat"
batch: "reading-r2"
style: "typos"
description: "Craft tabel: a cuting mat in the middle with a pair of sissors and a craft knive on it. To the left of the mat, five tubes of acrylic paint in a row - red, yelow, blu, whit and blak. A glue gunn at the back, and a roll of masking tap next to it."
requests:
  - text: "the yellow paint"
    targets: ["tube-2"]
  - text: "the scissors"
    targets: ["scissors-1"]
  - text: "something to stick things with"
    targets: ["gun-1", "tape-1"]
  - text: "the green paint"
    targets: []
objects:
  - id: "mat-1"
    category: "cutting mat"
    position: [0.1, 0.4, 0.002]
  - id: "scissors-1"
    category: "scissors"
    position: [0.05, 0.4, 0.01]
    rests_on: "mat-1"
  - id: "knife-1"
    category: "craft knife"
    position: [0.16, 0.4, 0.01]
    rests_on: "mat-1"
  - id: "tube-1"
    category: "tube"
    position: [-0.5, 0.4, 0.015]
    contents: "acrylic paint"
    color: "red"
  - id: "tube-2"
    category: "tube"
    position: [-0.44, 0.4, 0.015]
    contents: "acrylic paint"
    color: "yellow"
  - id: "tube-3"
    category: "tube"
    position: [-0.38, 0.4, 0.015]
    contents: "acrylic paint"
    color: "blue"
  - id: "tube-4"
    category: "tube"
    position: [-0.32, 0.4, 0.015]
    contents: "acrylic paint"
    color: "white"
  - id: "tube-5"
    category: "tube"
    position: [-0.26, 0.4, 0.015]
    contents: "acrylic paint"
    color: "black"
  - id: "gun-1"
    category: "glue gun"
    position: [0.05, 0.72, 0.05]
  - id: "tape-1"
    category: "tape"
    position: [0.2, 0.72, 0.025]
    kind: "masking"
