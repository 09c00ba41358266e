name: "g3a-sewing-table"
batch: "grounding-r3a"
description: >
  A sewing table with a sewing machine, a pair of fabric scissors, a red
  pincushion full of pins, a spool of white thread, a spool of black thread, a
  measuring tape, a seam ripper, a piece of tailor's chalk, a folded piece of
  blue fabric, a jar of buttons and an iron.
requests:
  - text: "black thread or white, doesn't matter"
    kind: "alternative"
    targets: ["thread-1", "thread-2"]
  - text: "I need something to measure her waist with"
    kind: "use"
    targets: ["tape-1"]
  - text: "argh I sewed this seam crooked, I have to undo it"
    kind: "need"
    targets: ["ripper-1"]
    why: "a seam ripper is the tool for unpicking a seam"
  - text: "not the white spool, the other one"
    kind: "negation"
    targets: ["thread-2"]
  - text: "pass me the stuff I was about to hem, the blue stuff"
    kind: "reference"
    targets: ["fabric-1"]
  - text: "something sharp to snip this thread"
    kind: "combined"
    targets: ["scissors-1", "ripper-1"]
    why: "a seam ripper has a small blade that cuts thread"
objects:
  - id: "machine-1"
    category: "sewing machine"
    position: [0.0, 0.55, 0.15]
  - id: "scissors-1"
    category: "fabric scissors"
    position: [-0.4, 0.2, 0.01]
  - id: "pins-1"
    category: "pincushion"
    color: "red"
    position: [-0.3, 0.35, 0.03]
  - id: "thread-1"
    category: "spool of thread"
    color: "white"
    position: [-0.15, 0.3, 0.025]
  - id: "thread-2"
    category: "spool of thread"
    color: "black"
    position: [-0.1, 0.32, 0.025]
  - id: "tape-1"
    category: "measuring tape"
    position: [0.15, 0.2, 0.01]
  - id: "ripper-1"
    category: "seam ripper"
    position: [0.25, 0.15, 0.005]
  - id: "chalk-1"
    category: "tailor's chalk"
    position: [0.3, 0.25, 0.005]
  - id: "fabric-1"
    category: "fabric"
    color: "blue"
    state: "folded"
    position: [0.0, 0.2, 0.02]
  - id: "buttons-1"
    category: "jar"
    contents: "buttons"
    position: [-0.45, 0.5, 0.05]
  - id: "iron-1"
    category: "iron"
    position: [0.45, 0.45, 0.07]
