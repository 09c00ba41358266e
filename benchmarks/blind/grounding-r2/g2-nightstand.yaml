name: "g2-nightstand"
batch: "grounding-r2"
description: "On the nightstand: a glass of water, a bottle of melatonin, reading glasses, a paperback novel, a Kindle, an alarm clock, a tube of hand cream, a ChapStick, a phone charger, a box of tissues and a mug of chamomile tea that's still warm."
requests:
  - text: "I can't fall asleep"
    kind: "need"
    targets: ["melatonin-1", "tea-1"]
    why: "chamomile tea is a common sleep aid"
  - text: "something to read"
    kind: "use"
    targets: ["book-1", "kindle-1"]
  - text: "my lips are so chapped"
    kind: "need"
    targets: ["chap-1"]
  - text: "is my sleep mask there?"
    kind: "category"
    targets: []
    why: "no sleep mask on the nightstand"
  - text: "the warm drink"
    kind: "combined"
    targets: ["tea-1"]
objects:
  - id: "water-1"
    category: "glass"
    position: [-0.15, 0.18, 0.07]
    contents: "water"
  - id: "melatonin-1"
    category: "bottle"
    position: [-0.04, 0.18, 0.05]
    contents: "melatonin"
  - id: "glasses-1"
    category: "reading glasses"
    position: [0.1, 0.15, 0.02]
  - id: "book-1"
    category: "book"
    position: [-0.1, 0.4, 0.02]
    kind: "paperback"
  - id: "kindle-1"
    category: "e-reader"
    position: [0.13, 0.4, 0.005]
    brand: "kindle"
  - id: "clock-1"
    category: "alarm clock"
    position: [0.0, 0.58, 0.05]
  - id: "cream-1"
    category: "tube"
    position: [-0.25, 0.45, 0.01]
    contents: "hand cream"
  - id: "chap-1"
    category: "lip balm"
    position: [0.22, 0.2, 0.01]
    brand: "chapstick"
  - id: "charger-1"
    category: "charger"
    position: [0.25, 0.58, 0.01]
    kind: "phone"
  - id: "tissues-1"
    category: "box"
    position: [-0.25, 0.62, 0.06]
    contents: "tissues"
  - id: "tea-1"
    category: "mug"
    position: [0.3, 0.36, 0.05]
    contents: "chamomile tea"
    temperature: "warm"
