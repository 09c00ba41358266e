name: r10b-child-kids-room
batch: "reading-r10b"
style: "child"
description: >
  on my table there is my dinosaur he is green and his name is Rex and he is
  the best. and my crayon box and the red crayon is outside because its broken
  in half. there's two teddys the brown one is mine and the white one is my
  sisters but she doesnt even play with it. my cup with juice in it mum said
  DONT SPILL IT. and a rock i found at the park its shiny
requests:
  - text: give me the white teddy
    targets: [teddy-2]
  - text: can I have a teddy bear
    targets: [teddy-1, teddy-2]
  - text: where's Rex
    targets: [dinosaur-1]
  - text: the broken crayon
    targets: [crayon-1]
  - text: my juice
    targets: [cup-1]
  - text: pass the crayons
    targets: [box-1]
objects:
  - id: dinosaur-1
    category: dinosaur
    position: [-0.3, 0.4, 0.06]
    color: green
    name: rex
    kind: toy
  - id: box-1
    category: box
    position: [0.1, 0.3, 0.015]
    contents: crayons
  - id: crayon-1
    category: crayon
    position: [0.22, 0.25, 0.005]
    color: red
    state: broken
  - id: teddy-1
    category: teddy bear
    position: [-0.1, 0.65, 0.1]
    color: brown
    owner: me
  - id: teddy-2
    category: teddy bear
    position: [0.2, 0.65, 0.1]
    color: white
    owner: sister
  - id: cup-1
    category: cup
    position: [0.35, 0.15, 0.05]
    contents: juice
  - id: rock-1
    category: rock
    position: [-0.1, 0.15, 0.02]
    state: shiny
