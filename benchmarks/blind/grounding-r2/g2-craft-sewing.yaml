name: "g2-craft-sewing"
batch: "grounding-r2"
description: "A sewing project on the craft table. There's a red pincushion stuck full of pins, a spool of white thread and a spool of black thread, fabric scissors, a seam ripper, a soft measuring tape, a metal thimble, a piece of blue denim, a box of buttons, and a cup of tea that went cold ages ago."
requests:
  - text: "thread, anything but white"
    kind: "negation"
    targets: ["thread-black"]
  - text: "something to measure around my waist"
    kind: "use"
    targets: ["mtape-1"]
  - text: "I sewed this wrong - something to undo the stitches?"
    kind: "use"
    targets: ["ripper-1"]
    why: "scissors could snip them but the seam ripper is the tool for it"
  - text: "I'd love a hot cup of something"
    kind: "combined"
    targets: []
    why: "the only drink is tea that has gone cold"
  - text: "that cup's gone cold, just bring it here and I'll reheat it"
    kind: "reference"
    targets: ["tea-1"]
objects:
  - id: "cushion-1"
    category: "pincushion"
    position: [-0.45, 0.3, 0.03]
    color: "red"
  - id: "thread-white"
    category: "thread"
    position: [-0.3, 0.3, 0.03]
    color: "white"
    kind: "spool"
  - id: "thread-black"
    category: "thread"
    position: [-0.2, 0.3, 0.03]
    color: "black"
    kind: "spool"
  - id: "scissors-1"
    category: "scissors"
    position: [0.0, 0.25, 0.01]
    kind: "fabric"
  - id: "ripper-1"
    category: "seam ripper"
    position: [0.12, 0.18, 0.01]
  - id: "mtape-1"
    category: "measuring tape"
    position: [0.25, 0.25, 0.01]
    kind: "soft"
  - id: "thimble-1"
    category: "thimble"
    position: [0.37, 0.18, 0.01]
    material: "metal"
  - id: "denim-1"
    category: "fabric"
    position: [0.0, 0.5, 0.01]
    color: "blue"
    material: "denim"
  - id: "buttons-1"
    category: "box"
    position: [0.35, 0.45, 0.02]
    contents: "buttons"
  - id: "tea-1"
    category: "cup"
    position: [0.45, 0.62, 0.05]
    contents: "tea"
    temperature: "cold"
