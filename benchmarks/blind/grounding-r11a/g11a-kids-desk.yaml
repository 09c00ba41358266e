name: g11a-kids-desk
batch: "grounding-r11a"
description: >
  A kid's desk after school: a Paw Patrol lunchbox, a pouch of Capri Sun, a
  red apple, a bag of Goldfish crackers, a box of Crayola markers, a yellow
  pencil, a pink eraser, a pencil sharpener, a ruler, a glue stick, a math
  workbook, and a LEGO spaceship the kid built yesterday.
requests:
  - text: "I have to draw a really straight line for my graph."
    kind: use
    targets: [ruler-1]
  - text: "Oops, I wrote the wrong answer on number six."
    kind: need
    targets: [eraser-1]
  - text: "Can I have my Goldfish now?"
    kind: brand
    targets: [bag-1]
  - text: "I'm hungry, can I have a snack?"
    kind: category
    targets: [apple-1, bag-1]
  - text: "I want to color this in, but not with a pencil."
    kind: negation
    targets: [box-1]
  - text: "Something crunchy to munch on?"
    kind: property
    targets: [apple-1, bag-1]
  - text: "Is there a drink that isn't juice?"
    kind: combined
    targets: []
    why: The only drink is the Capri Sun, which is juice.
  - text: "The one I made yesterday out of bricks, can you put it on the shelf?"
    kind: reference
    targets: [spaceship-1]
objects:
  - id: lunchbox-1
    category: lunchbox
    brand: "paw patrol"
    position: [-0.45, 0.50, 0.08]
  - id: juice-pouch-1
    category: juice pouch
    brand: "capri sun"
    contents: "juice"
    position: [-0.30, 0.45, 0.05]
  - id: apple-1
    category: apple
    color: "red"
    position: [-0.20, 0.35, 0.04]
  - id: bag-1
    category: bag
    brand: "goldfish"
    contents: "crackers"
    position: [-0.35, 0.25, 0.03]
  - id: box-1
    category: box
    brand: "crayola"
    contents: "markers"
    position: [0.00, 0.50, 0.02]
  - id: pencil-1
    category: pencil
    color: "yellow"
    position: [0.10, 0.20, 0.01]
  - id: eraser-1
    category: eraser
    color: "pink"
    position: [0.18, 0.22, 0.01]
  - id: sharpener-1
    category: pencil sharpener
    position: [0.25, 0.30, 0.02]
  - id: ruler-1
    category: ruler
    position: [0.05, 0.12, 0.00]
  - id: glue-stick-1
    category: glue stick
    position: [0.32, 0.20, 0.02]
  - id: workbook-1
    category: workbook
    subject: "math"
    position: [0.10, 0.35, 0.01]
  - id: spaceship-1
    category: toy spaceship
    brand: "lego"
    position: [0.45, 0.55, 0.06]
