name: "g2-kids-art-table"
batch: "grounding-r2"
description: "Art time at the kids' table. A box of Crayola crayons, a pack of washable markers, blue safety scissors, a glue stick, a tub of red Play-Doh and a tub of yellow Play-Doh, a jar of murky, dirty water with a paintbrush beside it, a watercolor palette and a stack of white paper."
requests:
  - text: "crayons or markers, something for colouring"
    kind: "alternative"
    targets: ["crayons-1", "markers-1"]
  - text: "that water's disgusting, can you hand it to me so I can tip it out?"
    kind: "reference"
    targets: ["jar-1"]
  - text: "Play-Doh, not the red one"
    kind: "negation"
    targets: ["pd-yellow"]
  - text: "something to paint with"
    kind: "use"
    targets: ["brush-1", "palette-1"]
    why: "the palette holds the paints; the brush applies them"
  - text: "the Crayola box"
    kind: "brand"
    targets: ["crayons-1"]
objects:
  - id: "crayons-1"
    category: "box"
    position: [-0.45, 0.3, 0.02]
    brand: "crayola"
    contents: "crayons"
  - id: "markers-1"
    category: "pack"
    position: [-0.3, 0.3, 0.02]
    contents: "markers"
    kind: "washable"
  - id: "scissors-1"
    category: "scissors"
    position: [-0.15, 0.25, 0.01]
    color: "blue"
    kind: "safety"
  - id: "gluestick-1"
    category: "glue stick"
    position: [0.0, 0.25, 0.05]
  - id: "pd-red"
    category: "tub"
    position: [0.15, 0.4, 0.04]
    brand: "play-doh"
    color: "red"
  - id: "pd-yellow"
    category: "tub"
    position: [0.27, 0.4, 0.04]
    brand: "play-doh"
    color: "yellow"
  - id: "jar-1"
    category: "jar"
    position: [0.42, 0.55, 0.06]
    contents: "water"
    state: "dirty"
  - id: "brush-1"
    category: "paintbrush"
    position: [0.42, 0.25, 0.01]
  - id: "palette-1"
    category: "palette"
    position: [0.2, 0.62, 0.01]
    kind: "watercolor"
  - id: "paper-1"
    category: "paper"
    position: [-0.2, 0.55, 0.01]
    color: "white"
    quantity: "stack"
