name: r13b-typos-kitchen
batch: "reading-r13b"
style: "typos"
description: >
  Ther's a cutting bord on the left with an onoin and two carots on it. Next to it
  is a sharp knfie and a bowl of peeled potatos. On the rigth side theres a
  colander, emtpy, and the kettel is at the back. Also a sauce pan with the lid on
  it, water in it but its not boilng yet.
requests:
  - text: a carrot
    targets: [carrot-1, carrot-2]
  - text: pass me the onion
    targets: [onion-1]
  - text: the knife
    targets: [knife-1]
  - text: the potatoes
    targets: [bowl-1]
  - text: the saucepan
    targets: [pan-1]
  - text: the colander
    targets: [colander-1]
objects:
  - id: board-1
    category: cutting board
    position: [-0.40, 0.25, 0.01]
  - id: onion-1
    category: onion
    position: [-0.44, 0.27, 0.05]
    rests_on: board-1
  - id: carrot-1
    category: carrot
    position: [-0.38, 0.22, 0.03]
    rests_on: board-1
  - id: carrot-2
    category: carrot
    position: [-0.36, 0.28, 0.03]
    rests_on: board-1
  - id: knife-1
    category: knife
    position: [-0.20, 0.22, 0.01]
    state: sharp
  - id: bowl-1
    category: bowl
    position: [-0.10, 0.35, 0.05]
    contents: peeled potatoes
  - id: colander-1
    category: colander
    position: [0.40, 0.30, 0.06]
    state: empty
  - id: kettle-1
    category: kettle
    position: [0.10, 0.65, 0.12]
  - id: pan-1
    category: saucepan
    position: [0.25, 0.50, 0.07]
    contents: water
  - id: lid-1
    category: lid
    position: [0.25, 0.50, 0.14]
    rests_on: pan-1
