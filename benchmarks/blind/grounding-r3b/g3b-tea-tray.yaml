name: "g3b-tea-tray"
batch: "grounding-r3b"
description: >
  An afternoon tea tray on the coffee table: a pot of freshly brewed tea, two
  empty teacups, scones and all the trimmings.
requests:
  - text: "something sweet to put in my tea"
    kind: "combined"
    targets: ["sugar", "honey"]
  - text: "a cup, not the flowery one"
    kind: "negation"
    targets: ["cupwhite"]
  - text: "anything dairy?"
    kind: "category"
    targets: ["milk", "cream"]
  - text: "the Bonne Maman, please"
    kind: "brand"
    targets: ["jam"]
  - text: "something to stir it with"
    kind: "use"
    targets: ["teaspoon"]
  - text: "are there biscuits, or shortbread?"
    kind: "alternative"
    targets: []
    why: "There are only scones; no biscuits or shortbread."
objects:
  - id: "tray"
    category: "tray"
    position: [0.00, 0.40, 0.01]
  - id: "teapot"
    category: "teapot"
    contents: "black tea"
    state: "hot"
    rests_on: "tray"
    position: [0.00, 0.55, 0.09]
  - id: "cupwhite"
    category: "teacup"
    color: "white"
    state: "empty"
    rests_on: "tray"
    position: [-0.20, 0.30, 0.04]
  - id: "cupflower"
    category: "teacup"
    color: "blue"
    pattern: "floral"
    state: "empty"
    rests_on: "tray"
    position: [0.20, 0.30, 0.04]
  - id: "milk"
    category: "jug"
    contents: "milk"
    rests_on: "tray"
    position: [-0.15, 0.50, 0.05]
  - id: "sugar"
    category: "bowl"
    contents: "sugar"
    rests_on: "tray"
    position: [0.15, 0.50, 0.04]
  - id: "honey"
    category: "jar"
    contents: "honey"
    rests_on: "tray"
    position: [0.25, 0.45, 0.05]
  - id: "scones"
    category: "plate"
    contents: "scones"
    rests_on: "tray"
    position: [0.00, 0.28, 0.03]
  - id: "jam"
    category: "jar"
    brand: "bonne maman"
    contents: "strawberry jam"
    rests_on: "tray"
    position: [-0.08, 0.38, 0.05]
  - id: "cream"
    category: "pot"
    contents: "clotted cream"
    rests_on: "tray"
    position: [0.08, 0.38, 0.04]
  - id: "teaspoon"
    category: "teaspoon"
    rests_on: "tray"
    position: [-0.28, 0.35, 0.02]
  - id: "strainer"
    category: "tea strainer"
    rests_on: "tray"
    position: [0.28, 0.58, 0.02]
