name: "g2-workshop-painting"
batch: "grounding-r2"
description: "A workbench set up for painting. Two cans of Behr paint: the white one has its lid off, the blue one is still sealed. There's a wooden stirring stick, a wide paintbrush, a narrow paintbrush, a paint roller, a plastic paint tray, a roll of blue painter's tape, a flathead screwdriver and a bottle of mineral spirits."
requests:
  - text: "something to pry the lid off the blue can"
    kind: "use"
    targets: ["sd-1"]
  - text: "the thinner brush"
    kind: "combined"
    targets: ["brush-narrow"]
  - text: "the can that's not open yet"
    kind: "negation"
    targets: ["paint-blue"]
  - text: "something to stir the paint"
    kind: "use"
    targets: ["stick-1"]
  - text: "the roller or a wide brush"
    kind: "alternative"
    targets: ["roller-1", "brush-wide"]
  - text: "the brush right beside the roller"
    kind: "reference"
    targets: ["brush-narrow"]
objects:
  - id: "paint-white"
    category: "can"
    position: [-0.4, 0.42, 0.1]
    brand: "behr"
    contents: "paint"
    color: "white"
    state: "open"
  - id: "paint-blue"
    category: "can"
    position: [-0.2, 0.42, 0.1]
    brand: "behr"
    contents: "paint"
    color: "blue"
    state: "sealed"
  - id: "stick-1"
    category: "stirring stick"
    position: [-0.3, 0.18, 0.005]
    material: "wood"
  - id: "brush-wide"
    category: "paintbrush"
    position: [-0.08, 0.2, 0.01]
    size: 2
  - id: "brush-narrow"
    category: "paintbrush"
    position: [0.06, 0.2, 0.01]
    size: 1
  - id: "roller-1"
    category: "paint roller"
    position: [0.2, 0.22, 0.03]
  - id: "tray-1"
    category: "paint tray"
    position: [0.08, 0.5, 0.03]
    material: "plastic"
  - id: "tape-1"
    category: "tape"
    position: [0.36, 0.18, 0.03]
    color: "blue"
    kind: "painter's"
  - id: "sd-1"
    category: "screwdriver"
    position: [0.35, 0.35, 0.015]
    kind: "flathead"
  - id: "spirits-1"
    category: "bottle"
    position: [0.45, 0.55, 0.12]
    contents: "mineral spirits"
