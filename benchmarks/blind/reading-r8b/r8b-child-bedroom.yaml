name: r8b-child-bedroom
batch: "reading-r8b"
style: "child"
description: >
  My table has got my dinosaurs on it. Theres a big T-rex and a little T-rex
  that is green and a stegosaurus that hasnt got a tail anymore because my
  brother broke it and he said sorry but he didnt mean it. My crayons are in
  a box, the box is blue. The red crayon is out of the box because I was
  using it. I drawed a picture of mummy and its next to the crayons. And my
  water bottle with unicorns is there too.
requests:
  - text: the little dinosaur
    targets: [dino-2]
  - text: give me a dinosaur
    targets: [dino-1, dino-2, dino-3]
  - text: the T-rex
    targets: [dino-1, dino-2]
  - text: the one with no tail
    targets: [dino-3]
  - text: can you get her unicorn bottle
    targets: [bottle-1]
  - text: the picture of mummy
    targets: [drawing-1]
objects:
  - id: dino-1
    category: dinosaur
    kind: t-rex
    size: 2
    position: [-0.3, 0.4, 0.08]
  - id: dino-2
    category: dinosaur
    kind: t-rex
    color: green
    size: 1
    position: [-0.15, 0.35, 0.04]
  - id: dino-3
    category: dinosaur
    kind: stegosaurus
    state: no tail
    position: [-0.2, 0.55, 0.05]
  - id: box-1
    category: box
    color: blue
    contents: crayons
    position: [0.25, 0.4, 0.03]
  - id: crayon-1
    category: crayon
    color: red
    position: [0.15, 0.25, 0.005]
  - id: drawing-1
    category: drawing
    subject: mummy
    position: [0.3, 0.2, 0.001]
  - id: bottle-1
    category: water bottle
    pattern: unicorns
    position: [0.45, 0.6, 0.1]
