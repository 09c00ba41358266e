name: r1-cont-desk-organizer
batch: reading-r1
style: containers
description: "A pen cup holding four pens: two red, two black. Beside it, to the right, a desk tray with a stapler and a roll of tape in it. A bottle of glue at the front."
requests:
  - text: "a red pen"
    targets: ["pen-1", "pen-2"]
  - text: "the stapler"
    targets: ["stapler-1"]
  - text: "the glue"
    targets: ["bottle-1"]
  - text: "a pen"
    targets: ["pen-1", "pen-2", "pen-3", "pen-4"]
objects:
  - {id: "pencup-1", category: "pen cup", position: [-0.2, 0.5, 0.05]}
  - {id: "pen-1", category: "pen", position: [-0.21, 0.5, 0.08], in: "pencup-1", color: "red"}
  - {id: "pen-2", category: "pen", position: [-0.195, 0.5, 0.08], in: "pencup-1", color: "red"}
  - {id: "pen-3", category: "pen", position: [-0.18, 0.5, 0.08], in: "pencup-1", color: "black"}
  - {id: "pen-4", category: "pen", position: [-0.165, 0.5, 0.08], in: "pencup-1", color: "black"}
  - {id: "tray-1", category: "tray", position: [0.1, 0.5, 0.015]}
  - {id: "stapler-1", category: "stapler", position: [0.06, 0.5, 0.035], in: "tray-1"}
  - {id: "tape-1", category: "tape", position: [0.15, 0.5, 0.03], in: "tray-1"}
  - {id: "bottle-1", category: "bottle", position: [0.0, 0.25, 0.05], contents: "glue"}
