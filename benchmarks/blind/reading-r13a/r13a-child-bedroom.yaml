name: r13a-child-bedroom
batch: "reading-r13a"
style: "child"
description: >
  On my table theres my dinosaur the green one and a red dinosaur that is
  smaller because he is the baby. And my crayon box. And there is a cup with
  two pencils in it a pink one and a yellow one. Mr Buttons is there too he is
  my teddy and he is brown and big. My lunchbox is there with a sandwich still
  in it because I didnt eat it dont tell mum. And a rock I found at the beach
  its really shiny!!
requests:
  - text: "the baby dinosaur"
    targets: [dino-2]
  - text: "a dinosaur"
    targets: [dino-1, dino-2]
  - text: "can you get Mr Buttons"
    targets: [teddy-1]
  - text: "the yellow pencil"
    targets: [pencil-2]
  - text: "the sandwich"
    targets: [sandwich-1]
  - text: "the blue dinosaur"
    targets: []
objects:
  - id: dino-1
    category: dinosaur
    position: [-0.30, 0.30, 0.06]
    color: green
    size: 2
  - id: dino-2
    category: dinosaur
    position: [-0.18, 0.28, 0.04]
    color: red
    size: 1
  - id: box-1
    category: crayon box
    position: [0.00, 0.20, 0.02]
  - id: cup-1
    category: cup
    position: [0.20, 0.45, 0.05]
  - id: pencil-1
    category: pencil
    position: [0.19, 0.45, 0.10]
    in: cup-1
    color: pink
  - id: pencil-2
    category: pencil
    position: [0.21, 0.45, 0.10]
    in: cup-1
    color: yellow
  - id: teddy-1
    category: teddy bear
    position: [-0.35, 0.60, 0.15]
    name: mr buttons
    color: brown
    size: big
  - id: lunchbox-1
    category: lunchbox
    position: [0.35, 0.20, 0.04]
  - id: sandwich-1
    category: sandwich
    position: [0.35, 0.20, 0.04]
    in: lunchbox-1
  - id: rock-1
    category: rock
    position: [0.10, 0.60, 0.02]
    state: shiny
