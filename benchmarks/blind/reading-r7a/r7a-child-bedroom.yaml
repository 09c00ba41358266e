name: r7a-child-bedroom
batch: "reading-r7a"
style: "child"
description: >
  on my table there is my crayon box and inside there is a red one and a blue one and a yellow one and the red one is broke.
  and theres my dinosaur he is green and his name is Chompy and he is the best.
  my cup of apple juice is there to and its MINE not my brothers.
  theres a space book with a rocket on the front.
  and two hair clips a pink one and a sparkly one.
requests:
  - text: get me Chompy
    targets: [dinosaur-1]
  - text: the broken crayon
    targets: [crayon-1]
  - text: can I have a crayon
    targets: [crayon-1, crayon-2, crayon-3]
  - text: my juice!
    targets: [cup-1]
  - text: a hair clip
    targets: [clip-1, clip-2]
  - text: the purple crayon
    targets: []
objects:
  - id: box-1
    category: box
    contents: crayons
    position: [-0.30, 0.30, 0.03]
  - id: crayon-1
    category: crayon
    color: red
    state: broken
    position: [-0.32, 0.30, 0.03]
    in: box-1
  - id: crayon-2
    category: crayon
    color: blue
    position: [-0.30, 0.30, 0.03]
    in: box-1
  - id: crayon-3
    category: crayon
    color: yellow
    position: [-0.28, 0.30, 0.03]
    in: box-1
  - id: dinosaur-1
    category: dinosaur
    color: green
    name: chompy
    position: [0.00, 0.45, 0.06]
  - id: cup-1
    category: cup
    contents: apple juice
    position: [0.30, 0.20, 0.05]
  - id: book-1
    category: book
    topic: space
    cover: rocket
    position: [0.10, 0.15, 0.01]
  - id: clip-1
    category: hair clip
    color: pink
    position: [0.40, 0.50, 0.01]
  - id: clip-2
    category: hair clip
    pattern: sparkly
    position: [0.45, 0.52, 0.01]
