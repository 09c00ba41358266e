name: g10a-kids-desk
batch: "grounding-r10a"
description: >
  A kid's homework desk: two yellow pencils, one freshly sharpened and one
  with a broken tip, a pink eraser, a pencil sharpener, a ruler, a
  calculator, a Lunchables tray, a Capri Sun juice pouch, a Pokémon folder,
  and a spiral notebook.
requests:
  - text: Oops, I got question four wrong.
    kind: need
    targets: [eraser-1]
  - text: I need to draw a straight line for my graph.
    kind: use
    targets: [ruler-1]
  - text: A yellow pencil that's ready to write with.
    kind: combined
    targets: [pencil-1]
    why: the other pencil's tip is broken
  - text: That one's tip snapped again. Give it here and I'll sharpen it.
    kind: reference
    targets: [pencil-2]
  - text: Can I have my Capri Sun?
    kind: brand
    targets: [pouch-1]
  - text: Is there any food on here?
    kind: category
    targets: [tray-1]
  - text: The calculator or the ruler, either one.
    kind: alternative
    targets: [calculator-1, ruler-1]
  - text: A pencil that isn't yellow.
    kind: negation
    targets: []
    why: both pencils are yellow
objects:
  - id: pencil-1
    category: pencil
    color: yellow
    state: sharpened
    position: [-0.40, 0.20, 0.01]
  - id: pencil-2
    category: pencil
    color: yellow
    state: broken tip
    position: [-0.35, 0.22, 0.01]
  - id: eraser-1
    category: eraser
    color: pink
    position: [-0.25, 0.18, 0.01]
  - id: sharpener-1
    category: pencil sharpener
    position: [-0.18, 0.30, 0.02]
  - id: ruler-1
    category: ruler
    position: [0.00, 0.12, 0.005]
  - id: calculator-1
    category: calculator
    position: [0.15, 0.25, 0.01]
  - id: tray-1
    category: lunch kit
    brand: lunchables
    position: [0.35, 0.45, 0.03]
  - id: pouch-1
    category: juice pouch
    brand: capri sun
    contents: juice
    position: [0.48, 0.40, 0.06]
  - id: folder-1
    category: folder
    pattern: pokémon
    position: [-0.10, 0.50, 0.005]
  - id: notebook-1
    category: notebook
    kind: spiral
    position: [0.10, 0.50, 0.01]
