name: r9a-child-kidsroom
batch: "reading-r9a"
style: "child"
description: >
  On my table there is my dinosaur he is a T-rex and he is green. And my other dinosaur is the long
  neck one and hes purple. There is a cup with my crayons in it and the red one is broke. My teddy
  is sitting on my drawing book. There is a apple but I dont like it.
requests:
  - text: the green dinosaur
    targets: [dino-1]
  - text: a dinosaur
    targets: [dino-1, dino-2]
  - text: the broken crayon
    targets: [crayon-1]
  - text: the drawing book
    targets: [book-1]
  - text: the teddy
    targets: [teddy-1]
  - text: the apple
    targets: [apple-1]
objects:
  - id: dino-1
    category: dinosaur
    position: [-0.30, 0.30, 0.06]
    kind: t-rex
    color: green
  - id: dino-2
    category: dinosaur
    position: [-0.10, 0.35, 0.08]
    kind: long neck
    color: purple
  - id: cup-1
    category: cup
    position: [0.20, 0.40, 0.05]
    contents: crayons
  - id: crayon-1
    category: crayon
    position: [0.20, 0.40, 0.07]
    in: cup-1
    color: red
    state: broken
  - id: book-1
    category: drawing book
    position: [0.10, 0.15, 0.01]
  - id: teddy-1
    category: teddy
    position: [0.10, 0.15, 0.10]
    rests_on: book-1
  - id: apple-1
    category: apple
    position: [0.40, 0.20, 0.04]
