name: "r2-containers-desk-pots"
batch: "reading-r2"
style: "containers"
description: "On my desk, at the back left, there's a pen holder with four pens in it: two blue, a black and a red. Next to it, on its right, is a little box of paper clips. In the middle there's a tray with three rubber stamps on it, and over on the right a mug of pencils. The stapler is in front of the box of paper clips."
requests:
  - text: "a blue pen"
    targets: ["pen-1", "pen-2"]
  - text: "the paper clips"
    targets: ["box-1"]
  - text: "a stamp"
    targets: ["stamp-1", "stamp-2", "stamp-3"]
  - text: "the pencils"
    targets: ["mug-1"]
objects:
  - id: "holder-1"
    category: "pen holder"
    position: [-0.3, 0.5, 0.05]
  - id: "pen-1"
    category: "pen"
    position: [-0.307, 0.5, 0.1]
    in: "holder-1"
    color: "blue"
  - id: "pen-2"
    category: "pen"
    position: [-0.294, 0.5, 0.1]
    in: "holder-1"
    color: "blue"
  - id: "pen-3"
    category: "pen"
    position: [-0.281, 0.5, 0.1]
    in: "holder-1"
    color: "black"
  - id: "pen-4"
    category: "pen"
    position: [-0.268, 0.5, 0.1]
    in: "holder-1"
    color: "red"
  - id: "box-1"
    category: "box"
    position: [-0.1, 0.5, 0.015]
    contents: "paper clip"
  - id: "tray-1"
    category: "tray"
    position: [0.15, 0.4, 0.01]
  - id: "stamp-1"
    category: "stamp"
    position: [0.1, 0.4, 0.03]
    rests_on: "tray-1"
  - id: "stamp-2"
    category: "stamp"
    position: [0.15, 0.4, 0.03]
    rests_on: "tray-1"
  - id: "stamp-3"
    category: "stamp"
    position: [0.2, 0.4, 0.03]
    rests_on: "tray-1"
  - id: "mug-1"
    category: "mug"
    position: [0.4, 0.55, 0.05]
    contents: "pencil"
  - id: "stapler-1"
    category: "stapler"
    position: [-0.1, 0.25, 0.025]
