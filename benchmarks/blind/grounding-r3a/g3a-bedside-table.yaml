name: "g3a-bedside-table"
batch: "grounding-r3a"
description: >
  A bedside table with a lamp, an iPhone, a glass of water, a paperback book,
  a pair of reading glasses, an alarm clock, a small bottle of melatonin pills,
  a ChapStick and a box of Kleenex.
requests:
  - text: "could you pass me that little bottle I took a pill from before bed"
    kind: "reference"
    targets: ["pills-1"]
  - text: "my lips are sooo chapped"
    kind: "need"
    targets: ["lipbalm-1"]
  - text: "kleenex pls"
    kind: "brand"
    targets: ["tissues-1"]
  - text: "got anything I could charge my phone with?"
    kind: "use"
    targets: []
    why: "there is a phone but no charger or cable on the table"
  - text: "hand me the thing I was reading last night"
    kind: "reference"
    targets: ["book-1"]
  - text: "my glasses or my phone, whichever you can reach"
    kind: "alternative"
    targets: ["glasses-1", "phone-1"]
objects:
  - id: "lamp-1"
    category: "lamp"
    position: [-0.15, 0.45, 0.2]
  - id: "phone-1"
    category: "phone"
    brand: "iphone"
    position: [0.15, 0.15, 0.005]
  - id: "glass-1"
    category: "glass"
    contents: "water"
    position: [0.2, 0.35, 0.06]
  - id: "book-1"
    category: "book"
    kind: "paperback"
    position: [0.0, 0.2, 0.015]
  - id: "glasses-1"
    category: "reading glasses"
    rests_on: "book-1"
    position: [0.0, 0.2, 0.04]
  - id: "clock-1"
    category: "alarm clock"
    position: [0.25, 0.5, 0.05]
  - id: "pills-1"
    category: "pill bottle"
    contents: "melatonin"
    position: [-0.25, 0.2, 0.04]
  - id: "lipbalm-1"
    category: "lip balm"
    brand: "chapstick"
    position: [-0.2, 0.1, 0.01]
  - id: "tissues-1"
    category: "tissue box"
    brand: "kleenex"
    position: [-0.3, 0.4, 0.06]
