name: "g2-school-desk-exam"
batch: "grounding-r2"
description: "Exam day. On my desk: a yellow pencil and a green pencil, both freshly sharpened; a red pencil snapped in half; a white eraser; a black Pilot gel pen; a clear plastic ruler; a protractor; a compass; a Casio scientific calculator; a bottle of water; and my pencil case, with a bag of gummy worms hidden beside it."
requests:
  - text: "a pencil that isn't broken"
    kind: "negation"
    targets: ["pencil-yellow", "pencil-green"]
  - text: "something to draw a circle with"
    kind: "use"
    targets: ["compass-1"]
  - text: "a sharpened pencil that isn't yellow"
    kind: "combined"
    targets: ["pencil-green"]
  - text: "hand me the Casio, would you"
    kind: "brand"
    targets: ["casio-1"]
  - text: "I'm starving and the exam hasn't even started"
    kind: "need"
    targets: ["gummies-1"]
objects:
  - id: "pencil-yellow"
    category: "pencil"
    position: [-0.4, 0.25, 0.005]
    color: "yellow"
    state: "sharpened"
  - id: "pencil-green"
    category: "pencil"
    position: [-0.33, 0.25, 0.005]
    color: "green"
    state: "sharpened"
  - id: "pencil-broken"
    category: "pencil"
    position: [-0.26, 0.25, 0.005]
    color: "red"
    state: "broken"
  - id: "eraser-1"
    category: "eraser"
    position: [-0.15, 0.25, 0.01]
    color: "white"
  - id: "pilot-1"
    category: "pen"
    position: [-0.05, 0.25, 0.005]
    brand: "pilot"
    color: "black"
    kind: "gel"
  - id: "ruler-1"
    category: "ruler"
    position: [0.0, 0.12, 0.003]
    material: "plastic"
    color: "clear"
  - id: "protractor-1"
    category: "protractor"
    position: [0.15, 0.25, 0.003]
  - id: "compass-1"
    category: "compass"
    position: [0.27, 0.25, 0.01]
  - id: "casio-1"
    category: "calculator"
    position: [0.35, 0.45, 0.01]
    brand: "casio"
    kind: "scientific"
  - id: "water-1"
    category: "bottle"
    position: [0.47, 0.25, 0.1]
    contents: "water"
  - id: "case-1"
    category: "pencil case"
    position: [-0.3, 0.55, 0.03]
  - id: "gummies-1"
    category: "bag"
    position: [-0.12, 0.55, 0.02]
    contents: "gummy worms"
