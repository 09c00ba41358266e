name: r9b-child-kidsroom
batch: "reading-r9b"
style: "child"
description: >
  My table has my dinosaur on it, the big green one, and the little dinosaur that is orange.
  Theres crayons, a red one and a blue one and a purple one but the purple one is broken. And
  my drawing of a cat. And my juice cup with the straw. Mummy says dont spill it.
requests:
  - text: give me the big dinosaur
    targets: [dino-1]
  - text: can I have a dinosaur
    targets: [dino-1, dino-2]
  - text: the broken crayon
    targets: [crayon-3]
  - text: a crayon
    targets: [crayon-1, crayon-2, crayon-3]
  - text: my juice
    targets: [cup-1]
  - text: the yellow crayon
    targets: []
objects:
  - {id: dino-1, category: toy dinosaur, color: green, size: 2, position: [-0.25, 0.35, 0.08]}
  - {id: dino-2, category: toy dinosaur, color: orange, size: 1, position: [-0.1, 0.35, 0.04]}
  - {id: crayon-1, category: crayon, color: red, position: [0.15, 0.15, 0.005]}
  - {id: crayon-2, category: crayon, color: blue, position: [0.2, 0.15, 0.005]}
  - {id: crayon-3, category: crayon, color: purple, state: broken, position: [0.25, 0.17, 0.005]}
  - {id: drawing-1, category: drawing, subject: cat, position: [0.0, 0.15, 0.001]}
  - {id: cup-1, category: cup, contents: juice, kind: straw cup, position: [0.35, 0.4, 0.06]}
