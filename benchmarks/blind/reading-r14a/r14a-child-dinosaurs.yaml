name: r14a-child-dinosaurs
batch: "reading-r14a"
style: "child"
description: >
  My table has got my dinosaurs on it. There is a big T-rex and a little
  T-rex and a green one with a really really long neck. My crayons are in
  the box but the red one is out because I was doing a volcano. There is my
  juice cup it is purple. And my drawing of Mummy. And Flop. Flop is my bunny
  and he is sitting on my drawing because he likes it.
requests:
  - text: can I have a dinosaur
    targets: [dino-1, dino-2, dino-3]
  - text: the little T-rex
    targets: [dino-2]
  - text: the red crayon
    targets: [crayon-1]
  - text: where's Flop? give me Flop
    targets: [bunny-1]
  - text: my drawing of Mummy
    targets: [drawing-1]
  - text: the long neck one
    targets: [dino-3]
objects:
  - id: dino-1
    category: dinosaur
    position: [-0.30, 0.40, 0.06]
    kind: t-rex
    size: 2
  - id: dino-2
    category: dinosaur
    position: [-0.18, 0.38, 0.035]
    kind: t-rex
    size: 1
  - id: dino-3
    category: dinosaur
    position: [-0.05, 0.45, 0.07]
    color: green
    kind: long neck
  - id: box-1
    category: box
    position: [0.25, 0.45, 0.03]
    contents: crayons
  - id: crayon-1
    category: crayon
    position: [0.15, 0.25, 0.005]
    color: red
  - id: cup-1
    category: cup
    position: [0.35, 0.20, 0.05]
    kind: juice
    color: purple
  - id: drawing-1
    category: drawing
    position: [0.0, 0.20, 0.001]
    kind: of mummy
  - id: bunny-1
    category: bunny
    position: [0.0, 0.20, 0.06]
    rests_on: drawing-1
    name: flop
