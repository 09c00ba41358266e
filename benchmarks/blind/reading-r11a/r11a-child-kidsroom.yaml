name: r11a-child-kidsroom
batch: "reading-r11a"
style: "child"
description: >
  On my table theres my dinosaur the green one and my other dinosaur that is red and
  his tail is broke. And my crayons, theres a blue crayon and a yellow crayon and a
  really really small orange one. My piggy bank is there its pink and it has money in
  it. And my drawing of mummy!! And a cup with juice but i didnt finish it.
requests:
  - text: "the dinosaur with the broken tail"
    targets: [dino-2]
  - text: "give me a dinosaur"
    targets: [dino-1, dino-2]
  - text: "the tiny crayon"
    targets: [crayon-3]
  - text: "a crayon"
    targets: [crayon-1, crayon-2, crayon-3]
  - text: "the piggy bank"
    targets: [piggybank-1]
  - text: "the purple crayon"
    targets: []
objects:
  - id: dino-1
    category: dinosaur
    position: [-0.3, 0.4, 0.05]
    color: green
  - id: dino-2
    category: dinosaur
    position: [-0.15, 0.5, 0.05]
    color: red
    state: broken
  - id: crayon-1
    category: crayon
    position: [0.1, 0.2, 0.005]
    color: blue
  - id: crayon-2
    category: crayon
    position: [0.14, 0.22, 0.005]
    color: yellow
  - id: crayon-3
    category: crayon
    position: [0.18, 0.18, 0.004]
    color: orange
    size: small
  - id: piggybank-1
    category: piggy bank
    position: [0.35, 0.6, 0.07]
    color: pink
    contents: money
  - id: drawing-1
    category: drawing
    position: [0.0, 0.3, 0.001]
    subject: mummy
  - id: cup-1
    category: cup
    position: [0.4, 0.25, 0.05]
    contents: juice
