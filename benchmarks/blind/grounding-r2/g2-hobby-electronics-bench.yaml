name: "g2-hobby-electronics-bench"
batch: "grounding-r2"
description: "Electronics hobby bench. A hot soldering iron sits in its stand, next to a spool of solder, a Raspberry Pi board, a blue Arduino Uno and a yellow multimeter. In front: wire strippers, needle-nose pliers, a roll of black electrical tape, a tube of flux, safety glasses and a can of Monster energy drink."
requests:
  - text: "something with caffeine"
    kind: "property"
    targets: ["monster-1"]
  - text: "something to check if this battery's dead"
    kind: "use"
    targets: ["mm-1"]
  - text: "I need to protect my eyes while I solder"
    kind: "need"
    targets: ["glasses-1"]
  - text: "one of the little computer boards"
    kind: "category"
    targets: ["rpi-1", "arduino-1"]
  - text: "the Arduino"
    kind: "brand"
    targets: ["arduino-1"]
  - text: "the one sitting in the stand - careful, it's hot"
    kind: "reference"
    targets: ["iron-1"]
objects:
  - id: "stand-1"
    category: "stand"
    position: [-0.4, 0.45, 0.03]
  - id: "iron-1"
    category: "soldering iron"
    position: [-0.4, 0.45, 0.07]
    rests_on: "stand-1"
    temperature: "hot"
  - id: "solder-1"
    category: "solder"
    position: [-0.22, 0.45, 0.03]
    kind: "spool"
  - id: "rpi-1"
    category: "circuit board"
    position: [-0.02, 0.45, 0.01]
    brand: "raspberry pi"
  - id: "arduino-1"
    category: "circuit board"
    position: [0.15, 0.45, 0.01]
    brand: "arduino"
    model: "uno"
    color: "blue"
  - id: "mm-1"
    category: "multimeter"
    position: [0.35, 0.45, 0.03]
    color: "yellow"
  - id: "strippers-1"
    category: "wire strippers"
    position: [-0.25, 0.2, 0.01]
  - id: "pliers-1"
    category: "pliers"
    position: [-0.1, 0.2, 0.01]
    kind: "needle-nose"
  - id: "etape-1"
    category: "tape"
    position: [0.04, 0.2, 0.02]
    kind: "electrical"
    color: "black"
  - id: "flux-1"
    category: "tube"
    position: [0.17, 0.2, 0.01]
    contents: "flux"
  - id: "glasses-1"
    category: "safety glasses"
    position: [0.3, 0.22, 0.02]
  - id: "monster-1"
    category: "can"
    position: [0.45, 0.25, 0.08]
    brand: "monster"
    contents: "energy drink"
