name: "r3b-non-native-hospital-tray"
style: "non-native"
batch: "reading-r3b"
description: >
  On the tray of my father bed there is one glass with water, two box of
  tissue, the remote for call the nurse, a banana, and his glasses what are
  inside the case, the case is black. The box of tissue blue is on the left
  side, the other one is green and is on the right side, behind of the case.
requests:
  - text: "please give him the glasses"
    targets: ["glasses-1"]
  - text: "one box of tissue"
    targets: ["box-1", "box-2"]
  - text: "the green box"
    targets: ["box-2"]
  - text: "the banana for him"
    targets: ["banana-1"]
  - text: "the remote for call nurse"
    targets: ["remote-1"]
objects:
  - id: "glass-1"
    category: "glass"
    position: [0.0, 0.3, 0.06]
    contents: "water"
  - id: "box-1"
    category: "box"
    position: [-0.3, 0.4, 0.05]
    contents: "tissues"
    color: "blue"
  - id: "box-2"
    category: "box"
    position: [0.3, 0.4, 0.05]
    contents: "tissues"
    color: "green"
  - id: "remote-1"
    category: "remote"
    position: [0.12, 0.15, 0.01]
    kind: "nurse call"
  - id: "banana-1"
    category: "banana"
    position: [-0.15, 0.15, 0.02]
  - id: "case-1"
    category: "case"
    position: [0.3, 0.15, 0.02]
    color: "black"
  - id: "glasses-1"
    category: "glasses"
    position: [0.3, 0.15, 0.02]
    in: "case-1"
