name: "g3b-bakery-counter"
batch: "grounding-r3b"
description: >
  The counter of a small neighbourhood bakery first thing in the morning, with
  a tray of pastries, a couple of loaves and the shop's own bits and pieces.
requests:
  - text: "something with chocolate, but not a muffin"
    kind: "combined"
    targets: ["painchoc"]
  - text: "I'll take a muffin that's not chocolate"
    kind: "negation"
    targets: ["muffinblue"]
  - text: "some bread, please"
    kind: "category"
    targets: ["baguette", "sourdough"]
    why: "The croissant and other pastries are pastries, not bread loaves."
  - text: "do you have a bagel, or a pretzel maybe?"
    kind: "alternative"
    targets: []
    why: "There is neither a bagel nor a pretzel on the counter."
  - text: "hand me something to pick these up with so I'm not touching them"
    kind: "use"
    targets: ["tongs"]
  - text: "that long one at the back there"
    kind: "reference"
    targets: ["baguette"]
objects:
  - id: "tray"
    category: "tray"
    position: [0.00, 0.30, 0.01]
  - id: "croissant"
    category: "croissant"
    rests_on: "tray"
    position: [-0.15, 0.25, 0.04]
  - id: "painchoc"
    category: "pain au chocolat"
    rests_on: "tray"
    position: [-0.05, 0.25, 0.04]
  - id: "cinnamon"
    category: "cinnamon roll"
    rests_on: "tray"
    position: [0.05, 0.25, 0.04]
  - id: "muffinblue"
    category: "muffin"
    flavor: "blueberry"
    rests_on: "tray"
    position: [0.12, 0.32, 0.05]
  - id: "muffinchoc"
    category: "muffin"
    flavor: "chocolate"
    rests_on: "tray"
    position: [0.18, 0.32, 0.05]
  - id: "baguette"
    category: "baguette"
    position: [0.00, 0.60, 0.04]
  - id: "sourdough"
    category: "sourdough loaf"
    position: [-0.30, 0.50, 0.06]
  - id: "tongs"
    category: "tongs"
    position: [0.30, 0.20, 0.02]
  - id: "bag"
    category: "paper bag"
    position: [0.35, 0.40, 0.01]
  - id: "reader"
    category: "card reader"
    position: [0.40, 0.15, 0.03]
  - id: "coffee"
    category: "cup"
    contents: "coffee"
    position: [-0.40, 0.20, 0.05]
