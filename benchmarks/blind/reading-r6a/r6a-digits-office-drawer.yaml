name: r6a-digits-office-drawer
batch: "reading-r6a"
style: "digits"
description: >
  Emptied the desk drawer onto the desk: 4 pencils (2 sharpened, 2 blunt), 1 eraser, 3
  highlighters - yellow, pink and green - and 2 notebooks, a big A4 spiral one and a small black
  one. Plus a pair of scissors, one 30 cm ruler and a couple of USB sticks.
requests:
  - text: "a sharpened pencil"
    targets: [pencil-1, pencil-2]
  - text: "a pencil"
    targets: [pencil-1, pencil-2, pencil-3, pencil-4]
  - text: "the pink highlighter"
    targets: [hl-2]
  - text: "a highlighter"
    targets: [hl-1, hl-2, hl-3]
  - text: "the small black notebook"
    targets: [nb-2]
  - text: "one of the USB sticks"
    targets: [usb-1, usb-2]
  - text: "the ruler"
    targets: [ruler-1]
objects:
  - id: pencil-1
    category: pencil
    position: [-0.4, 0.2, 0.005]
    state: sharpened
  - id: pencil-2
    category: pencil
    position: [-0.38, 0.24, 0.005]
    state: sharpened
  - id: pencil-3
    category: pencil
    position: [-0.36, 0.28, 0.005]
    state: blunt
  - id: pencil-4
    category: pencil
    position: [-0.34, 0.32, 0.005]
    state: blunt
  - id: eraser-1
    category: eraser
    position: [-0.2, 0.15, 0.01]
  - id: hl-1
    category: highlighter
    position: [0.0, 0.2, 0.01]
    color: yellow
  - id: hl-2
    category: highlighter
    position: [0.04, 0.2, 0.01]
    color: pink
  - id: hl-3
    category: highlighter
    position: [0.08, 0.2, 0.01]
    color: green
  - id: nb-1
    category: notebook
    position: [-0.1, 0.55, 0.01]
    kind: spiral
    format: a4
    size: 2
  - id: nb-2
    category: notebook
    position: [0.15, 0.55, 0.01]
    color: black
    size: 1
  - id: scissors-1
    category: scissors
    position: [0.35, 0.3, 0.005]
  - id: ruler-1
    category: ruler
    position: [0.0, 0.38, 0.002]
    length: 30 cm
  - id: usb-1
    category: usb stick
    position: [0.4, 0.55, 0.005]
  - id: usb-2
    category: usb stick
    position: [0.45, 0.5, 0.005]
