name: "r3a-child-dinosaurs"
style: "child"
batch: "reading-r3a"
description: >
  my table has my dinosors on it. there is a big green t rex and a little t rex
  that is green too and a blue one with a long long neck. and my red fire truck.
  teddy is siting on the fire truck because he is the driver. the big t rex is
  next to the fire truck and the little one is hiding behind him
requests:
  - text: "can you get the big t rex"
    targets: ["dino-1"]
  - text: "the one with the long neck"
    targets: ["dino-3"]
  - text: "i want teddy"
    targets: ["teddy-1"]
  - text: "give me the fire truck"
    targets: ["truck-1"]
  - text: "a green dinosaur"
    targets: ["dino-1", "dino-2"]
objects:
  - id: "dino-1"
    category: "dinosaur"
    position: [0.10, 0.35, 0.08]
    kind: "t rex"
    color: "green"
    size: 2
  - id: "dino-2"
    category: "dinosaur"
    position: [0.10, 0.50, 0.04]
    kind: "t rex"
    color: "green"
    size: 1
  - id: "dino-3"
    category: "dinosaur"
    position: [-0.30, 0.40, 0.07]
    kind: "long neck"
    color: "blue"
  - id: "truck-1"
    category: "fire truck"
    position: [0.30, 0.35, 0.05]
    color: "red"
  - id: "teddy-1"
    category: "teddy bear"
    position: [0.30, 0.35, 0.15]
    rests_on: "truck-1"
