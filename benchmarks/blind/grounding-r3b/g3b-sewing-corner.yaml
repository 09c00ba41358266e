name: "g3b-sewing-corner"
batch: "grounding-r3b"
description: >
  A sewing corner by the window, with a half-hemmed blue skirt laid out,
  notions scattered around it and a cup of tea going cold.
requests:
  - text: "hand me some thread"
    kind: "category"
    targets: ["threadred", "threadwhite"]
  - text: "thread that would match a white shirt"
    kind: "combined"
    targets: ["threadwhite"]
  - text: "somethin to measure with?"
    kind: "use"
    targets: ["tapemeasure"]
  - text: "ouch, I keep stabbing my finger pushing this needle through"
    kind: "need"
    targets: ["thimble"]
  - text: "the yellow thing, hand it over"
    kind: "property"
    targets: ["tapemeasure"]
  - text: "the chalk or, um, a pencil? anything to mark the hem with"
    kind: "alternative"
    targets: ["chalk"]
    why: "There is no pencil; the tailor's chalk is the only marking tool."
objects:
  - id: "skirt"
    category: "skirt"
    color: "blue"
    position: [0.00, 0.35, 0.01]
  - id: "pincushion"
    category: "pincushion"
    color: "red"
    position: [-0.30, 0.45, 0.03]
  - id: "scissors"
    category: "fabric scissors"
    position: [0.25, 0.20, 0.01]
  - id: "threadred"
    category: "spool"
    contents: "thread"
    color: "red"
    position: [-0.20, 0.55, 0.02]
  - id: "threadwhite"
    category: "spool"
    contents: "thread"
    color: "white"
    position: [-0.12, 0.56, 0.02]
  - id: "tapemeasure"
    category: "tape measure"
    color: "yellow"
    position: [0.30, 0.45, 0.01]
  - id: "seamripper"
    category: "seam ripper"
    position: [0.15, 0.55, 0.01]
  - id: "thimble"
    category: "thimble"
    material: "metal"
    position: [-0.35, 0.25, 0.01]
  - id: "needlecase"
    category: "needle case"
    position: [-0.25, 0.30, 0.01]
  - id: "chalk"
    category: "tailor's chalk"
    color: "white"
    position: [0.10, 0.18, 0.005]
  - id: "buttons"
    category: "tin"
    contents: "buttons"
    position: [0.38, 0.60, 0.03]
  - id: "tea"
    category: "cup"
    contents: "tea"
    state: "cold"
    position: [-0.40, 0.60, 0.05]
