name: "g2-tea-tray"
batch: "grounding-r2"
description: "A tea tray on the dining table. On the tray: a white china teapot of hot Earl Grey, a small jug of milk, a pot of clotted cream, a full teacup of tea, an empty teacup, a bowl of sugar cubes, a plate of lemon slices, a plate of scones and one teaspoon. Off the tray to the right are a jar of raspberry jam and a second teaspoon."
requests:
  - text: "hand me the thing the teapot's sitting on"
    kind: "reference"
    targets: ["tray-1"]
  - text: "something to put on my scone"
    kind: "use"
    targets: ["jam-1", "cream-1"]
  - text: "lemon or milk for my tea"
    kind: "alternative"
    targets: ["lemon-1", "milk-1"]
  - text: "a teacup that isn't full"
    kind: "negation"
    targets: ["cup-empty"]
  - text: "I take my tea with a little sweetness"
    kind: "need"
    targets: ["sugar-1"]
    why: "jam isn't what people sweeten tea with"
objects:
  - id: "tray-1"
    category: "tray"
    position: [0.0, 0.4, 0.01]
    size: 2
  - id: "teapot-1"
    category: "teapot"
    position: [-0.25, 0.5, 0.1]
    rests_on: "tray-1"
    material: "china"
    color: "white"
    contents: "earl grey tea"
    temperature: "hot"
  - id: "milk-1"
    category: "jug"
    position: [-0.3, 0.25, 0.05]
    rests_on: "tray-1"
    contents: "milk"
    size: 1
  - id: "cream-1"
    category: "pot"
    position: [-0.1, 0.42, 0.03]
    rests_on: "tray-1"
    contents: "clotted cream"
  - id: "cup-full"
    category: "teacup"
    position: [-0.05, 0.28, 0.05]
    rests_on: "tray-1"
    contents: "tea"
    state: "full"
  - id: "cup-empty"
    category: "teacup"
    position: [0.1, 0.28, 0.05]
    rests_on: "tray-1"
    state: "empty"
  - id: "sugar-1"
    category: "bowl"
    position: [0.25, 0.25, 0.04]
    rests_on: "tray-1"
    contents: "sugar cubes"
  - id: "lemon-1"
    category: "plate"
    position: [0.05, 0.55, 0.02]
    rests_on: "tray-1"
    contents: "lemon slices"
  - id: "scones-1"
    category: "plate"
    position: [0.25, 0.5, 0.03]
    rests_on: "tray-1"
    contents: "scones"
  - id: "spoon-1"
    category: "teaspoon"
    position: [-0.15, 0.19, 0.01]
    rests_on: "tray-1"
  - id: "jam-1"
    category: "jar"
    position: [0.55, 0.4, 0.05]
    contents: "jam"
    flavor: "raspberry"
  - id: "spoon-2"
    category: "teaspoon"
    position: [0.5, 0.2, 0.01]
