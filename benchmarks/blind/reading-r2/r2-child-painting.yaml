name: "r2-child-painting"
batch: "reading-r2"
style: "child"
description: "we are doing painting. i have paper and it has got a rainbow on it. there is paint pots, red and yellow and blue, in a line behind the paper. red is first. and a brush. the brush is in the water. the water is in a jam jar. and glitter glue, it is gold. and my apron is on the table too it has got dots on."
requests:
  - text: "the blue paint"
    targets: ["pot-3"]
  - text: "the paintbrush"
    targets: ["brush-1"]
  - text: "the yellow one"
    targets: ["pot-2"]
  - text: "my apron"
    targets: ["apron-1"]
objects:
  - id: "paper-1"
    category: "paper"
    position: [0.0, 0.3, 0.001]
    picture: "rainbow"
  - id: "pot-1"
    category: "pot"
    position: [-0.12, 0.55, 0.03]
    contents: "red paint"
  - id: "pot-2"
    category: "pot"
    position: [-0.02, 0.55, 0.03]
    contents: "yellow paint"
  - id: "pot-3"
    category: "pot"
    position: [0.08, 0.55, 0.03]
    contents: "blue paint"
  - id: "jar-1"
    category: "jar"
    position: [0.28, 0.5, 0.06]
    contents: "water"
  - id: "brush-1"
    category: "paintbrush"
    position: [0.28, 0.5, 0.1]
    in: "jar-1"
  - id: "glue-1"
    category: "glitter glue"
    position: [-0.32, 0.3, 0.05]
    color: "gold"
  - id: "apron-1"
    category: "apron"
    position: [0.42, 0.22, 0.01]
    pattern: "dots"
