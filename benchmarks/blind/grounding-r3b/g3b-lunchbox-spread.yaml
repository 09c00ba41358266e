name: "g3b-lunchbox-spread"
batch: "grounding-r3b"
description: >
  A child's school lunch unpacked on the kitchen table: an open lunchbox with a
  sandwich still inside and snacks spread around it.
requests:
  - text: "anything dairy in here?"
    kind: "category"
    targets: ["yogurt", "cheese"]
  - text: "a drink that's not juice"
    kind: "negation"
    targets: ["water"]
  - text: "something crunchy that's not a cookie"
    kind: "combined"
    targets: ["carrots", "appleslices"]
    why: "The granola bar is a chewy one."
  - text: "something sweet to drink"
    kind: "combined"
    targets: ["juice"]
  - text: "that one's mine, the pink bottle"
    kind: "reference"
    targets: ["water"]
  - text: "something chewy"
    kind: "property"
    targets: ["granola"]
objects:
  - id: "lunchbox"
    category: "lunchbox"
    state: "open"
    position: [0.00, 0.45, 0.04]
  - id: "sandwich"
    category: "sandwich"
    kind: "peanut butter"
    in: "lunchbox"
    position: [0.00, 0.45, 0.03]
  - id: "appleslices"
    category: "container"
    contents: "apple slices"
    position: [-0.30, 0.30, 0.03]
  - id: "carrots"
    category: "bag"
    contents: "carrot sticks"
    position: [-0.20, 0.22, 0.02]
  - id: "yogurt"
    category: "tube"
    brand: "go-gurt"
    contents: "yogurt"
    flavor: "strawberry"
    position: [-0.05, 0.20, 0.01]
  - id: "juice"
    category: "juice box"
    brand: "honest kids"
    contents: "apple juice"
    position: [0.20, 0.25, 0.05]
  - id: "cheese"
    category: "cheese"
    brand: "babybel"
    position: [0.10, 0.18, 0.02]
  - id: "cookies"
    category: "bag"
    brand: "oreo"
    contents: "cookies"
    position: [0.30, 0.40, 0.03]
  - id: "napkin"
    category: "napkin"
    position: [0.35, 0.18, 0.005]
  - id: "water"
    category: "water bottle"
    color: "pink"
    contents: "water"
    position: [-0.38, 0.50, 0.10]
  - id: "granola"
    category: "bar"
    contents: "granola"
    kind: "chewy"
    position: [0.25, 0.55, 0.01]
