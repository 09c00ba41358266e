name: r4a-child-craft-table
batch: "reading-r4a"
style: "child"
description: >
  We are doing crafts!! There is glue, the purple glue stick, and glitter, gold
  glitter and pink glitter. And the scissors with the orange handles those are
  mine and the big scissors are only for grown ups. There are three pom poms,
  red yellow and blue, and I glued the blue one on my card. The card is for
  grandma. And there is two paper, a white one and a green one.
requests:
  - text: "the glue"
    targets: [gluestick-1]
  - text: "her scissors"
    targets: [scissors-1]
  - text: "a pom pom"
    targets: [pompom-1, pompom-2, pompom-3]
  - text: "the card for grandma"
    targets: [card-1]
  - text: "some glitter"
    targets: [glitter-1, glitter-2]
  - text: "the green paper"
    targets: [paper-2]
objects:
  - id: gluestick-1
    category: glue stick
    position: [-0.4, 0.3, 0.02]
    color: purple
  - id: glitter-1
    category: glitter
    position: [-0.25, 0.45, 0.03]
    color: gold
  - id: glitter-2
    category: glitter
    position: [-0.18, 0.45, 0.03]
    color: pink
  - id: scissors-1
    category: scissors
    position: [0.3, 0.2, 0.005]
    handle: orange
    size: 1
  - id: scissors-2
    category: scissors
    position: [0.45, 0.3, 0.005]
    size: 2
  - id: pompom-1
    category: pom pom
    position: [0.0, 0.5, 0.01]
    color: red
  - id: pompom-2
    category: pom pom
    position: [0.05, 0.5, 0.01]
    color: yellow
  - id: card-1
    category: card
    position: [0.1, 0.25, 0.002]
    for: grandma
  - id: pompom-3
    category: pom pom
    position: [0.1, 0.25, 0.012]
    rests_on: card-1
    color: blue
  - id: paper-1
    category: paper
    position: [-0.1, 0.7, 0.001]
    color: white
  - id: paper-2
    category: paper
    position: [0.2, 0.7, 0.001]
    color: green
