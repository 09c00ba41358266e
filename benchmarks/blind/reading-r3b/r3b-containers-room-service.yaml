name: "r3b-containers-room-service"
style: "containers"
batch: "reading-r3b"
description: >
  On the room service tray there's a cup of tea, a bowl of porridge with a
  spoon next to it, a little basket with three bread rolls in it, a small jug
  of milk and a mini box of cereal. The tray is on the desk by the window, and
  the newspaper is on the bed, not the tray.
requests:
  - text: "could you pass me a bread roll"
    targets: ["roll-1", "roll-2", "roll-3"]
  - text: "the milk"
    targets: ["jug-1"]
  - text: "the whole basket, please"
    targets: ["basket-1"]
  - text: "my tea"
    targets: ["cup-1"]
  - text: "the porridge"
    targets: ["bowl-1"]
objects:
  - id: "tray-1"
    category: "tray"
    position: [0.0, 0.4, 0.01]
  - id: "cup-1"
    category: "cup"
    position: [-0.15, 0.3, 0.05]
    rests_on: "tray-1"
    contents: "tea"
  - id: "bowl-1"
    category: "bowl"
    position: [0.0, 0.3, 0.045]
    rests_on: "tray-1"
    contents: "porridge"
  - id: "spoon-1"
    category: "spoon"
    position: [0.1, 0.3, 0.025]
    rests_on: "tray-1"
  - id: "basket-1"
    category: "basket"
    position: [-0.1, 0.5, 0.05]
    rests_on: "tray-1"
  - id: "roll-1"
    category: "bread roll"
    position: [-0.13, 0.5, 0.06]
    in: "basket-1"
  - id: "roll-2"
    category: "bread roll"
    position: [-0.07, 0.5, 0.06]
    in: "basket-1"
  - id: "roll-3"
    category: "bread roll"
    position: [-0.1, 0.53, 0.08]
    in: "basket-1"
  - id: "jug-1"
    category: "jug"
    position: [0.1, 0.5, 0.06]
    rests_on: "tray-1"
    contents: "milk"
  - id: "box-1"
    category: "box"
    position: [0.18, 0.42, 0.06]
    rests_on: "tray-1"
    contents: "cereal"
