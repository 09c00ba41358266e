name: "r3a-typos-chopping"
style: "typos"
batch: "reading-r3a"
description: >
  Theres a choping board in the midle with a knfie on it, three tomatos and an
  onoin next to the bord on the rigth, a bottel of olive oil at the back and the
  salt grinder beside it. Oh and a glas of red wine, thats mine, on the left.
requests:
  - text: "the knife"
    targets: ["knife-1"]
  - text: "a tomato"
    targets: ["tomato-1", "tomato-2", "tomato-3"]
  - text: "the oil"
    targets: ["bottle-1"]
  - text: "the chopping board"
    targets: ["board-1"]
  - text: "my wine"
    targets: ["glass-1"]
objects:
  - id: "board-1"
    category: "chopping board"
    position: [0.000, 0.350, 0.010]
  - id: "knife-1"
    category: "knife"
    position: [0.000, 0.350, 0.025]
    rests_on: "board-1"
  - id: "tomato-1"
    category: "tomato"
    position: [0.280, 0.300, 0.030]
  - id: "tomato-2"
    category: "tomato"
    position: [0.330, 0.350, 0.030]
  - id: "tomato-3"
    category: "tomato"
    position: [0.280, 0.400, 0.030]
  - id: "onion-1"
    category: "onion"
    position: [0.400, 0.450, 0.040]
  - id: "bottle-1"
    category: "bottle"
    position: [-0.050, 0.750, 0.130]
    contents: "olive oil"
  - id: "grinder-1"
    category: "salt grinder"
    position: [0.100, 0.750, 0.070]
  - id: "glass-1"
    category: "glass"
    position: [-0.400, 0.350, 0.080]
    contents: "red wine"
