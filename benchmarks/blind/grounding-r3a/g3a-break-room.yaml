name: "g3a-break-room"
batch: "grounding-r3a"
description: >
  An office break-room table with a pot of coffee, an empty white mug, a red
  mug of tea, a box of Dunkin' donuts, a bottle of Coffee-mate creamer, a bowl
  of sugar packets, a Chobani strawberry yogurt, a can of Red Bull, a can of
  lime LaCroix, a stack of napkins and a green apple.
requests:
  - text: "anything with caffeine? I'm dying here"
    kind: "property"
    targets: ["coffee-1", "mug-2", "redbull-1"]
    why: "coffee, black tea and Red Bull all have caffeine"
  - text: "a fizzy drink that isn't an energy drink"
    kind: "combined"
    targets: ["lacroix-1"]
  - text: "oh nice, someone brought Dunkin'? pass it over"
    kind: "brand"
    targets: ["donuts-1"]
  - text: "I skipped breakfast and I'm starving"
    kind: "need"
    targets: ["donuts-1", "yogurt-1", "apple-1"]
  - text: "my tea, the red mug I left here earlier"
    kind: "reference"
    targets: ["mug-2"]
  - text: "something healthy, not the donuts"
    kind: "negation"
    targets: ["yogurt-1", "apple-1"]
objects:
  - id: "coffee-1"
    category: "coffee pot"
    contents: "coffee"
    position: [-0.45, 0.5, 0.1]
  - id: "mug-1"
    category: "mug"
    color: "white"
    state: "empty"
    position: [-0.3, 0.3, 0.05]
  - id: "mug-2"
    category: "mug"
    color: "red"
    contents: "tea"
    position: [-0.15, 0.2, 0.05]
  - id: "donuts-1"
    category: "box"
    brand: "dunkin'"
    contents: "donuts"
    position: [0.05, 0.5, 0.04]
  - id: "creamer-1"
    category: "bottle"
    brand: "coffee-mate"
    contents: "creamer"
    position: [-0.3, 0.55, 0.08]
  - id: "bowl-1"
    category: "bowl"
    contents: "sugar packets"
    position: [-0.1, 0.45, 0.03]
  - id: "yogurt-1"
    category: "yogurt"
    brand: "chobani"
    flavor: "strawberry"
    position: [0.2, 0.25, 0.04]
  - id: "redbull-1"
    category: "can"
    brand: "red bull"
    position: [0.3, 0.4, 0.06]
  - id: "lacroix-1"
    category: "can"
    brand: "lacroix"
    flavor: "lime"
    position: [0.4, 0.35, 0.06]
  - id: "napkins-1"
    category: "napkins"
    position: [0.5, 0.15, 0.01]
  - id: "apple-1"
    category: "apple"
    color: "green"
    position: [0.1, 0.15, 0.04]
