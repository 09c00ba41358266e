name: "r3b-typos-kitchen-counter"
style: "typos"
batch: "reading-r3b"
description: >
  on the coutner theres a bowl of bannanas, a mug of cofee thats gone cold,
  three oranegs in a row at the frnot, a glas bottle of olive oli, and a
  choping bord with a knfie on it. the toastre is unpluged at the back
requests:
  - text: "an orange"
    targets: ["orange-1", "orange-2", "orange-3"]
  - text: "the knife"
    targets: ["knife-1"]
  - text: "the chopping board"
    targets: ["board-1"]
  - text: "the olive oil"
    targets: ["bottle-1"]
  - text: "my coffee"
    targets: ["mug-1"]
objects:
  - id: "bowl-1"
    category: "bowl"
    position: [-0.4, 0.4, 0.05]
    contents: "bananas"
  - id: "mug-1"
    category: "mug"
    position: [-0.2, 0.35, 0.05]
    contents: "coffee"
    state: "cold"
  - id: "orange-1"
    category: "orange"
    position: [-0.1, 0.12, 0.04]
  - id: "orange-2"
    category: "orange"
    position: [0.0, 0.12, 0.04]
  - id: "orange-3"
    category: "orange"
    position: [0.1, 0.12, 0.04]
  - id: "bottle-1"
    category: "bottle"
    position: [0.05, 0.45, 0.12]
    material: "glass"
    contents: "olive oil"
  - id: "board-1"
    category: "chopping board"
    position: [0.35, 0.3, 0.01]
  - id: "knife-1"
    category: "knife"
    position: [0.35, 0.3, 0.025]
    rests_on: "board-1"
  - id: "toaster-1"
    category: "toaster"
    position: [0.2, 0.7, 0.1]
    state: "unplugged"
