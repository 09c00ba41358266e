name: "g2-workshop-fasteners"
batch: "grounding-r2"
description: "Repair job on the workbench: a teal Makita cordless drill, a box of wood screws, a tub of drywall anchors, a jar of assorted bolts, a level, a carpenter's pencil, a hacksaw, a roll of silver duct tape, a tube of Gorilla Glue, and two wooden boards stacked one on the other with a clamp on top holding them together."
requests:
  - text: "something to cut through this metal pipe"
    kind: "use"
    targets: ["hacksaw-1"]
  - text: "I need to check if the shelf is straight"
    kind: "use"
    targets: ["level-1"]
  - text: "the board underneath the other one"
    kind: "reference"
    targets: ["board-1"]
  - text: "I need something sticky, quick"
    kind: "property"
    targets: ["duct-1", "gorilla-1"]
  - text: "a hammer or a mallet"
    kind: "alternative"
    targets: []
    why: "neither is on the bench"
objects:
  - id: "makita-1"
    category: "drill"
    position: [-0.4, 0.45, 0.1]
    brand: "makita"
    kind: "cordless"
    color: "teal"
  - id: "screws-1"
    category: "box"
    position: [-0.2, 0.3, 0.02]
    contents: "wood screws"
  - id: "anchors-1"
    category: "tub"
    position: [-0.05, 0.3, 0.03]
    contents: "drywall anchors"
  - id: "bolts-1"
    category: "jar"
    position: [0.1, 0.3, 0.05]
    contents: "bolts"
  - id: "level-1"
    category: "level"
    position: [0.0, 0.12, 0.02]
  - id: "cpencil-1"
    category: "pencil"
    position: [0.25, 0.18, 0.005]
    kind: "carpenter's"
  - id: "hacksaw-1"
    category: "hacksaw"
    position: [-0.35, 0.18, 0.02]
  - id: "duct-1"
    category: "tape"
    position: [0.3, 0.4, 0.03]
    kind: "duct"
    color: "silver"
  - id: "gorilla-1"
    category: "tube"
    position: [0.44, 0.25, 0.01]
    brand: "gorilla"
    contents: "glue"
  - id: "board-1"
    category: "board"
    position: [0.2, 0.65, 0.01]
    material: "wood"
  - id: "board-2"
    category: "board"
    position: [0.2, 0.65, 0.03]
    rests_on: "board-1"
    material: "wood"
  - id: "clamp-1"
    category: "clamp"
    position: [0.2, 0.65, 0.06]
    rests_on: "board-2"
