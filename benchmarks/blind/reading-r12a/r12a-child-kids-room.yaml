name: r12a-child-kids-room
batch: "reading-r12a"
style: "child"
description: >
  My table has got my dinosaurs on it. Theres a big green T-rex and a small
  green one thats the baby. And a purple one with a really long neck. My
  pencil case is next to them and it is a shark!! Theres a cup with juice in
  it but I didnt drink it all. And my lego car that I made, its red, and it had
  4 wheels but one fell off so the wheel is just next to it.
requests:
  - text: get me the baby dinosaur
    targets: [dino-2]
  - text: a green dinosaur
    targets: [dino-1, dino-2]
  - text: the big T-rex
    targets: [dino-1]
  - text: my juice
    targets: [cup-1]
  - text: the wheel that fell off
    targets: [wheel-1]
  - text: the shark pencil case
    targets: [pencilcase-1]
objects:
  - id: dino-1
    category: dinosaur
    position: [-0.3, 0.4, 0.08]
    color: green
    kind: t-rex
    size: 2
  - id: dino-2
    category: dinosaur
    position: [-0.18, 0.38, 0.04]
    color: green
    size: 1
    state: baby
  - id: dino-3
    category: dinosaur
    position: [-0.05, 0.45, 0.07]
    color: purple
    kind: long neck
  - id: pencilcase-1
    category: pencil case
    position: [0.12, 0.4, 0.03]
    shape: shark
  - id: cup-1
    category: cup
    position: [0.3, 0.2, 0.05]
    contents: juice
  - id: car-1
    category: toy car
    position: [0.2, 0.6, 0.03]
    color: red
    material: lego
  - id: wheel-1
    category: wheel
    position: [0.28, 0.6, 0.01]
