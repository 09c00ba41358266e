name: "g2-craft-table"
batch: "grounding-r2"
description: "The craft table is a mess of supplies. Elmer's white glue in a bottle, a purple glue stick, orange-handled Fiskars scissors, an X-Acto craft knife, a roll of Scotch tape, a pack of colored construction paper, a box of markers with a jar of gold glitter just behind it, a paintbrush and a ruler."
requests:
  - text: "something to stick these two bits of paper together"
    kind: "use"
    targets: ["glue-1", "gluestick-1", "tape-1"]
  - text: "careful, is anything sharp here? hand it to me"
    kind: "property"
    targets: ["scissors-1", "knife-1"]
  - text: "something sticky that isn't tape"
    kind: "combined"
    targets: ["glue-1", "gluestick-1"]
  - text: "pass the X-Acto"
    kind: "brand"
    targets: ["knife-1"]
  - text: "the jar behind the markers"
    kind: "reference"
    targets: ["glitter-1"]
objects:
  - id: "glue-1"
    category: "bottle"
    position: [-0.45, 0.3, 0.07]
    brand: "elmer's"
    contents: "glue"
    color: "white"
  - id: "gluestick-1"
    category: "glue stick"
    position: [-0.35, 0.3, 0.05]
    color: "purple"
  - id: "scissors-1"
    category: "scissors"
    position: [-0.2, 0.25, 0.01]
    brand: "fiskars"
    color: "orange"
  - id: "knife-1"
    category: "craft knife"
    position: [-0.08, 0.25, 0.01]
    brand: "x-acto"
  - id: "tape-1"
    category: "tape"
    position: [0.05, 0.3, 0.02]
    brand: "scotch"
  - id: "paper-1"
    category: "paper"
    position: [0.15, 0.5, 0.01]
    kind: "construction"
    color: "mixed"
  - id: "markers-1"
    category: "box"
    position: [0.4, 0.3, 0.02]
    contents: "markers"
  - id: "glitter-1"
    category: "jar"
    position: [0.4, 0.5, 0.04]
    contents: "glitter"
    color: "gold"
  - id: "brush-1"
    category: "paintbrush"
    position: [0.25, 0.18, 0.01]
  - id: "ruler-1"
    category: "ruler"
    position: [0.0, 0.12, 0.005]
