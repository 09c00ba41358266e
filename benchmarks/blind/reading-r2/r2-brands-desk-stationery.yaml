name: "r2-brands-desk-stationery"
batch: "reading-r2"
style: "brands"
description: "On my desk, roughly left to right: a black Sharpie, two Bic biros (a blue one and a black one), a pad of Post-its, a Moleskine notebook with a yellow Stabilo highlighter lying on it, a Casio calculator, and a Logitech mouse at the far right. My copy of Middlemarch is at the back, behind the notebook."
requests:
  - text: "the black Bic"
    targets: ["pen-black"]
  - text: "Middlemarch"
    targets: ["book-1"]
  - text: "the Moleskine"
    targets: ["notebook-1"]
  - text: "something to highlight with"
    targets: ["hl-1"]
objects:
  - id: "marker-1"
    category: "marker"
    position: [-0.45, 0.3, 0.008]
    brand: "sharpie"
    color: "black"
  - id: "pen-blue"
    category: "pen"
    position: [-0.35, 0.3, 0.005]
    brand: "bic"
    kind: "biro"
    color: "blue"
  - id: "pen-black"
    category: "pen"
    position: [-0.29, 0.3, 0.005]
    brand: "bic"
    kind: "biro"
    color: "black"
  - id: "pad-1"
    category: "pad"
    position: [-0.15, 0.3, 0.01]
    brand: "post-it"
  - id: "notebook-1"
    category: "notebook"
    position: [0.03, 0.3, 0.01]
    brand: "moleskine"
  - id: "hl-1"
    category: "highlighter"
    position: [0.03, 0.3, 0.028]
    rests_on: "notebook-1"
    brand: "stabilo"
    color: "yellow"
  - id: "calc-1"
    category: "calculator"
    position: [0.22, 0.3, 0.01]
    brand: "casio"
  - id: "mouse-1"
    category: "mouse"
    position: [0.42, 0.3, 0.02]
    brand: "logitech"
  - id: "book-1"
    category: "book"
    position: [0.03, 0.6, 0.02]
    title: "middlemarch"
