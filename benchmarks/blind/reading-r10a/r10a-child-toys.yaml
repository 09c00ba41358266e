name: r10a-child-toys
batch: "reading-r10a"
style: "child"
description: >
  my table has my dinosaurs on it. theres a big green one and a little one thats Rexy hes
  orange. my pink pony is next to Rexy and she has a rainbow tail. and my bouncy ball its
  sparkly. and a juice box its apple but I drinked it all. my drawing of a cat is at the
  front its the best one I did.
requests:
  - text: can you get Rexy
    targets: [dino-2]
  - text: the big dinosaur
    targets: [dino-1]
  - text: a dinosaur
    targets: [dino-1, dino-2]
  - text: the pony with the rainbow tail
    targets: [pony-1]
  - text: the sparkly ball
    targets: [ball-1]
  - text: the cat picture
    targets: [drawing-1]
objects:
  - id: dino-1
    category: dinosaur
    position: [-0.3, 0.45, 0.08]
    color: green
    size: 2
  - id: dino-2
    category: dinosaur
    position: [0.0, 0.45, 0.04]
    color: orange
    size: 1
    name: rexy
  - id: pony-1
    category: pony
    position: [0.12, 0.45, 0.05]
    color: pink
    tail: rainbow
  - id: ball-1
    category: ball
    position: [0.35, 0.3, 0.03]
    kind: bouncy
    pattern: sparkly
  - id: juicebox-1
    category: juice box
    position: [0.4, 0.62, 0.05]
    flavor: apple
    state: empty
  - id: drawing-1
    category: drawing
    position: [-0.1, 0.15, 0.001]
    subject: cat
