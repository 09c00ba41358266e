name: r4b-digits-office
batch: "reading-r4b"
style: "digits"
description: >
  Stationery table restock: 5 HB pencils, 2 red pens + 1 green pen, a pair of AA
  batteries, 1 box of staples, 3 sticky note pads (2 yellow, 1 pink), a couple of
  USB sticks, 1 ruler, 30cm.
requests:
  - text: a pencil
    targets: [pencil-1, pencil-2, pencil-3, pencil-4, pencil-5]
  - text: the green pen
    targets: [pen-3]
  - text: one AA battery
    targets: [battery-1, battery-2]
  - text: yellow sticky notes
    targets: [pad-1, pad-2]
  - text: the pink pad
    targets: [pad-3]
  - text: a USB stick
    targets: [usb-1, usb-2]
  - text: an eraser
    targets: []
objects:
  - {id: pencil-1, category: pencil, grade: hb, position: [-0.50, 0.30, 0.005]}
  - {id: pencil-2, category: pencil, grade: hb, position: [-0.48, 0.31, 0.005]}
  - {id: pencil-3, category: pencil, grade: hb, position: [-0.46, 0.32, 0.005]}
  - {id: pencil-4, category: pencil, grade: hb, position: [-0.44, 0.33, 0.005]}
  - {id: pencil-5, category: pencil, grade: hb, position: [-0.42, 0.34, 0.005]}
  - {id: pen-1, category: pen, color: red, position: [-0.25, 0.30, 0.005]}
  - {id: pen-2, category: pen, color: red, position: [-0.22, 0.31, 0.005]}
  - {id: pen-3, category: pen, color: green, position: [-0.19, 0.32, 0.005]}
  - {id: battery-1, category: battery, kind: aa, position: [0.00, 0.20, 0.007]}
  - {id: battery-2, category: battery, kind: aa, position: [0.02, 0.20, 0.007]}
  - {id: box-1, category: box, contents: staples, position: [0.15, 0.45, 0.01]}
  - {id: pad-1, category: sticky note pad, color: yellow, position: [0.30, 0.30, 0.01]}
  - {id: pad-2, category: sticky note pad, color: yellow, position: [0.38, 0.30, 0.01]}
  - {id: pad-3, category: sticky note pad, color: pink, position: [0.46, 0.30, 0.01]}
  - {id: usb-1, category: usb stick, position: [0.10, 0.65, 0.005]}
  - {id: usb-2, category: usb stick, position: [0.14, 0.65, 0.005]}
  - {id: ruler-1, category: ruler, length: 30cm, position: [-0.10, 0.70, 0.002]}
