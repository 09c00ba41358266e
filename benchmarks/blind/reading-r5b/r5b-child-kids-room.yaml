name: r5b-child-kids-room
batch: "reading-r5b"
style: "child"
description: >
  On my table theres my dinosaur Rex, he is green and he is really big. And
  there is a little dinosaur too he is orange and he is Rex's baby. I have
  crayons a red one and a blue one and a purple one but the purple one is
  broken because Max sat on it. My lunchbox is there it has got Spiderman on it.
  And there is a cup with juice in it but I dont like that juice.
requests:
  - text: can I have Rex
    targets: [dino-1]
  - text: give me the little dinosaur
    targets: [dino-2]
  - text: a crayon
    targets: [crayon-1, crayon-2, crayon-3]
  - text: the broken crayon
    targets: [crayon-3]
  - text: my Spiderman lunchbox
    targets: [lunchbox-1]
  - text: the juice
    targets: [cup-1]
objects:
  - {id: dino-1, category: dinosaur, position: [-0.25, 0.35, 0.10], color: green, size: 2, name: rex}
  - {id: dino-2, category: dinosaur, position: [-0.10, 0.32, 0.04], color: orange, size: 1}
  - {id: crayon-1, category: crayon, position: [0.05, 0.12, 0.01], color: red}
  - {id: crayon-2, category: crayon, position: [0.10, 0.12, 0.01], color: blue}
  - {id: crayon-3, category: crayon, position: [0.15, 0.14, 0.01], color: purple, state: broken}
  - {id: lunchbox-1, category: lunchbox, position: [0.30, 0.40, 0.05], pattern: spiderman}
  - {id: cup-1, category: cup, position: [0.30, 0.15, 0.05], contents: juice}
