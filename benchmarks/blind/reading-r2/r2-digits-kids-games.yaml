name: "r2-digits-kids-games"
batch: "reading-r2"
style: "digits"
description: "Kids' table. At the back: 1 jar of marbles, 3 toy soldiers in a row, a couple of dice, and a single spinning top. Nearer: a pair of binoculars (toy ones), 2 yo-yos - one red, 1 green - and half a dozen playing cards spread out face up in a line on the right."
requests:
  - text: "a die"
    targets: ["die-1", "die-2"]
  - text: "the marbles"
    targets: ["jar-1"]
  - text: "the red yo-yo"
    targets: ["yoyo-1"]
  - text: "a toy soldier"
    targets: ["soldier-1", "soldier-2", "soldier-3"]
objects:
  - id: "jar-1"
    category: "jar"
    position: [-0.4, 0.6, 0.06]
    contents: "marble"
  - id: "soldier-1"
    category: "toy soldier"
    position: [-0.15, 0.6, 0.03]
  - id: "soldier-2"
    category: "toy soldier"
    position: [-0.09, 0.6, 0.03]
  - id: "soldier-3"
    category: "toy soldier"
    position: [-0.03, 0.6, 0.03]
  - id: "die-1"
    category: "die"
    position: [0.2, 0.55, 0.008]
  - id: "die-2"
    category: "die"
    position: [0.24, 0.57, 0.008]
  - id: "top-1"
    category: "spinning top"
    position: [0.4, 0.6, 0.03]
  - id: "binoculars-1"
    category: "binoculars"
    position: [-0.4, 0.3, 0.03]
    kind: "toy"
  - id: "yoyo-1"
    category: "yo-yo"
    position: [-0.2, 0.3, 0.025]
    color: "red"
  - id: "yoyo-2"
    category: "yo-yo"
    position: [-0.12, 0.3, 0.025]
    color: "green"
  - id: "card-1"
    category: "playing card"
    position: [0.12, 0.2, 0.001]
    state: "face up"
  - id: "card-2"
    category: "playing card"
    position: [0.19, 0.2, 0.001]
    state: "face up"
  - id: "card-3"
    category: "playing card"
    position: [0.26, 0.2, 0.001]
    state: "face up"
  - id: "card-4"
    category: "playing card"
    position: [0.33, 0.2, 0.001]
    state: "face up"
  - id: "card-5"
    category: "playing card"
    position: [0.4, 0.2, 0.001]
    state: "face up"
  - id: "card-6"
    category: "playing card"
    position: [0.47, 0.2, 0.001]
    state: "face up"
