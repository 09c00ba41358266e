name: "r3b-terse-list-hotel-desk"
style: "terse-list"
batch: "reading-r3b"
description: >
  hotel desk rm 214: kettle at the back, two white mugs (one upside down),
  box of tea bags, tv remote w/ the key card on top of it. phone charger
  plugged in back left.
requests:
  - text: "grab me the key card"
    targets: ["card-1"]
  - text: "the mug thats upside down"
    targets: ["mug-2"]
  - text: "pass me the tv remote"
    targets: ["remote-1"]
  - text: "a mug pls"
    targets: ["mug-1", "mug-2"]
  - text: "the tea bags"
    targets: ["box-1"]
objects:
  - id: "kettle-1"
    category: "kettle"
    position: [0.0, 0.6, 0.12]
  - id: "mug-1"
    category: "mug"
    position: [0.15, 0.35, 0.05]
    color: "white"
  - id: "mug-2"
    category: "mug"
    position: [0.25, 0.35, 0.05]
    color: "white"
    state: "upside down"
  - id: "box-1"
    category: "box"
    position: [-0.15, 0.4, 0.04]
    contents: "tea bags"
  - id: "remote-1"
    category: "remote"
    position: [0.35, 0.2, 0.01]
    kind: "tv"
  - id: "card-1"
    category: "key card"
    position: [0.35, 0.2, 0.025]
    rests_on: "remote-1"
  - id: "charger-1"
    category: "phone charger"
    position: [-0.45, 0.65, 0.02]
    state: "plugged in"
