name: "r3b-non-native-reception"
style: "non-native"
batch: "reading-r3b"
description: >
  At the reception desk there is two stapler, one black and one red, the red
  is more big. There is a cup with many pens inside, a small plant in the
  corner at right in the back, the bell for to ring, and three folder making
  a stack, one over the other. The two of down are blue and the one on the top
  is red.
requests:
  - text: "the stapler more big"
    targets: ["stapler-2"]
  - text: "the red folder"
    targets: ["folder-3"]
  - text: "a blue folder"
    targets: ["folder-1", "folder-2"]
  - text: "the cup with the pens"
    targets: ["cup-1"]
  - text: "the bell"
    targets: ["bell-1"]
objects:
  - id: "stapler-1"
    category: "stapler"
    position: [-0.4, 0.3, 0.03]
    color: "black"
    size: 1
  - id: "stapler-2"
    category: "stapler"
    position: [-0.25, 0.3, 0.035]
    color: "red"
    size: 2
  - id: "cup-1"
    category: "cup"
    position: [0.0, 0.35, 0.05]
    contents: "pens"
  - id: "plant-1"
    category: "plant"
    position: [0.5, 0.7, 0.1]
  - id: "bell-1"
    category: "bell"
    position: [0.15, 0.15, 0.03]
  - id: "folder-1"
    category: "folder"
    position: [0.3, 0.45, 0.005]
    color: "blue"
  - id: "folder-2"
    category: "folder"
    position: [0.3, 0.45, 0.015]
    rests_on: "folder-1"
    color: "blue"
  - id: "folder-3"
    category: "folder"
    position: [0.3, 0.45, 0.025]
    rests_on: "folder-2"
    color: "red"
