name: "r3b-child-tea-party"
style: "child"
batch: "reading-r3b"
description: >
  me and teddy are having a tea party. teddy is sitting on the table which is
  naughty. theres the teapot its white with flowers on and three little cups,
  two pink ones and a white one. and a plate with four biscuits on it, the
  chocolate ones, yum. and a spoon for stirring the pretend tea.
requests:
  - text: "a pink cup"
    targets: ["cup-1", "cup-2"]
  - text: "can i have a biscuit"
    targets: ["biscuit-1", "biscuit-2", "biscuit-3", "biscuit-4"]
  - text: "give me teddy"
    targets: ["teddy-1"]
  - text: "the white cup"
    targets: ["cup-3"]
objects:
  - id: "teddy-1"
    category: "teddy bear"
    position: [-0.4, 0.5, 0.12]
  - id: "teapot-1"
    category: "teapot"
    position: [0.0, 0.55, 0.08]
    color: "white"
    pattern: "flowers"
  - id: "cup-1"
    category: "cup"
    position: [-0.15, 0.3, 0.03]
    color: "pink"
  - id: "cup-2"
    category: "cup"
    position: [0.0, 0.3, 0.03]
    color: "pink"
  - id: "cup-3"
    category: "cup"
    position: [0.15, 0.3, 0.03]
    color: "white"
  - id: "plate-1"
    category: "plate"
    position: [0.35, 0.3, 0.01]
  - id: "biscuit-1"
    category: "biscuit"
    position: [0.32, 0.27, 0.02]
    rests_on: "plate-1"
    flavor: "chocolate"
  - id: "biscuit-2"
    category: "biscuit"
    position: [0.38, 0.27, 0.02]
    rests_on: "plate-1"
    flavor: "chocolate"
  - id: "biscuit-3"
    category: "biscuit"
    position: [0.32, 0.33, 0.02]
    rests_on: "plate-1"
    flavor: "chocolate"
  - id: "biscuit-4"
    category: "biscuit"
    position: [0.38, 0.33, 0.02]
    rests_on: "plate-1"
    flavor: "chocolate"
  - id: "spoon-1"
    category: "spoon"
    position: [0.2, 0.15, 0.005]
