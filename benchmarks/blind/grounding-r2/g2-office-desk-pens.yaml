name: "g2-office-desk-pens"
batch: "grounding-r2"
description: "Office desk. Silver laptop in the middle. To its right, lying in a row: a blue Bic pen, a red Bic pen, a yellow pencil, a black Sharpie marker, a yellow highlighter. Spiral notepad on the left, black stapler behind it. Scissors behind the pens, and a white mug of coffee that's gone cold in the back right corner."
requests:
  - text: "gotta write this phone number down before I forget it"
    kind: "need"
    targets: ["pen-blue", "pen-red", "pencil-1", "sharpie-1"]
    why: "anything that writes; a highlighter is a poor choice for writing a number"
  - text: "pass me the Sharpie"
    kind: "brand"
    targets: ["sharpie-1"]
  - text: "something to cut this paper"
    kind: "use"
    targets: ["scissors-1"]
  - text: "a pen, but not the blue one"
    kind: "negation"
    targets: ["pen-red"]
    why: "the Sharpie is a marker, not a pen"
  - text: "something yellow I can write with"
    kind: "combined"
    targets: ["pencil-1", "hl-1"]
    why: "a highlighter writes, if only faintly"
  - text: "is there a pencil that isn't yellow?"
    kind: "negation"
    targets: []
    why: "the only pencil is yellow"
objects:
  - id: "laptop-1"
    category: "laptop"
    position: [0.0, 0.4, 0.01]
    color: "silver"
  - id: "pen-blue"
    category: "pen"
    position: [0.22, 0.25, 0.01]
    brand: "bic"
    color: "blue"
  - id: "pen-red"
    category: "pen"
    position: [0.28, 0.25, 0.01]
    brand: "bic"
    color: "red"
  - id: "pencil-1"
    category: "pencil"
    position: [0.34, 0.25, 0.01]
    color: "yellow"
  - id: "sharpie-1"
    category: "marker"
    position: [0.4, 0.25, 0.01]
    brand: "sharpie"
    color: "black"
  - id: "hl-1"
    category: "highlighter"
    position: [0.46, 0.25, 0.01]
    color: "yellow"
  - id: "notepad-1"
    category: "notepad"
    position: [-0.35, 0.25, 0.005]
    kind: "spiral"
  - id: "stapler-1"
    category: "stapler"
    position: [-0.4, 0.5, 0.03]
    color: "black"
  - id: "scissors-1"
    category: "scissors"
    position: [0.33, 0.45, 0.01]
  - id: "mug-1"
    category: "mug"
    position: [0.45, 0.62, 0.05]
    contents: "coffee"
    color: "white"
    temperature: "cold"
