name: "r3b-operator-notes-pharmacy-counter"
style: "operator-notes"
batch: "reading-r3b"
description: >
  Dispensing counter, 09:05. Five white paper prescription bags in a single
  row along the back, left to right, spaced 12 cm; bags 2 and 4 are stapled
  shut, bags 1, 3 and 5 are open. Front left: plastic tray with 3 amber pill
  bottles on it, all capped. Front centre: one blue ballpoint pen. Front
  right: card terminal, switched off. Counter otherwise clear.
requests:
  - text: "the second bag from the left"
    targets: ["bag-2"]
  - text: "a stapled bag"
    targets: ["bag-2", "bag-4"]
  - text: "one of the pill bottles"
    targets: ["bottle-1", "bottle-2", "bottle-3"]
  - text: "the rightmost bag"
    targets: ["bag-5"]
  - text: "the pen"
    targets: ["pen-1"]
objects:
  - id: "bag-1"
    category: "bag"
    position: [-0.24, 0.6, 0.1]
    color: "white"
    material: "paper"
    kind: "prescription"
    state: "open"
  - id: "bag-2"
    category: "bag"
    position: [-0.12, 0.6, 0.1]
    color: "white"
    material: "paper"
    kind: "prescription"
    state: "stapled"
  - id: "bag-3"
    category: "bag"
    position: [0.0, 0.6, 0.1]
    color: "white"
    material: "paper"
    kind: "prescription"
    state: "open"
  - id: "bag-4"
    category: "bag"
    position: [0.12, 0.6, 0.1]
    color: "white"
    material: "paper"
    kind: "prescription"
    state: "stapled"
  - id: "bag-5"
    category: "bag"
    position: [0.24, 0.6, 0.1]
    color: "white"
    material: "paper"
    kind: "prescription"
    state: "open"
  - id: "tray-1"
    category: "tray"
    position: [-0.35, 0.2, 0.01]
    material: "plastic"
  - id: "bottle-1"
    category: "pill bottle"
    position: [-0.4, 0.2, 0.05]
    rests_on: "tray-1"
    color: "amber"
    state: "capped"
  - id: "bottle-2"
    category: "pill bottle"
    position: [-0.35, 0.2, 0.05]
    rests_on: "tray-1"
    color: "amber"
    state: "capped"
  - id: "bottle-3"
    category: "pill bottle"
    position: [-0.3, 0.2, 0.05]
    rests_on: "tray-1"
    color: "amber"
    state: "capped"
  - id: "pen-1"
    category: "pen"
    position: [0.0, 0.15, 0.005]
    color: "blue"
    kind: "ballpoint"
  - id: "terminal-1"
    category: "card terminal"
    position: [0.35, 0.2, 0.03]
    state: "off"
