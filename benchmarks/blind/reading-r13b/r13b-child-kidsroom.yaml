name: r13b-child-kidsroom
batch: "reading-r13b"
style: "child"
description: >
  On my table there is my dinosaurs, the green one and the T-rex, the T-rex is red
  and he is the best. and there is lots of crayons like five of them. The blue
  crayon is broken because Max stepped on it. there is a cup with juice in it, its
  apple juice. My sisters doll is there too but its hers not mine. And a book about
  space with a rocket on it.
requests:
  - text: give me the red dinosaur
    targets: [dino-2]
  - text: can I have a dinosaur
    targets: [dino-1, dino-2]
  - text: the broken crayon
    targets: [crayon-1]
  - text: a crayon
    targets: [crayon-1, crayon-2, crayon-3, crayon-4, crayon-5]
  - text: the space book
    targets: [book-1]
  - text: your sister's doll
    targets: [doll-1]
objects:
  - id: dino-1
    category: dinosaur
    position: [-0.30, 0.30, 0.04]
    color: green
  - id: dino-2
    category: dinosaur
    position: [-0.18, 0.32, 0.06]
    color: red
    kind: t-rex
  - id: crayon-1
    category: crayon
    position: [0.00, 0.15, 0.005]
    color: blue
    state: broken
  - id: crayon-2
    category: crayon
    position: [0.04, 0.16, 0.005]
  - id: crayon-3
    category: crayon
    position: [0.08, 0.14, 0.005]
  - id: crayon-4
    category: crayon
    position: [0.12, 0.17, 0.005]
  - id: crayon-5
    category: crayon
    position: [0.15, 0.13, 0.005]
  - id: cup-1
    category: cup
    position: [0.30, 0.25, 0.05]
    contents: apple juice
  - id: doll-1
    category: doll
    position: [0.10, 0.50, 0.05]
    owner: sister
  - id: book-1
    category: book
    position: [0.35, 0.45, 0.01]
    topic: space
    cover: rocket
