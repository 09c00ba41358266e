name: r13b-typos-bedside
batch: "reading-r13b"
style: "typos"
description: >
  bedside tabel: a lamp, my phnoe on charge, a glas of water, 2 pill bottels (the
  white one is vitamins, the orange one is my headache pills), the book im reading
  face down, earplugs in a littel case, and a candel that smells of lavendar.
requests:
  - text: my headache pills
    targets: [bottle-2]
  - text: a pill bottle
    targets: [bottle-1, bottle-2]
  - text: the phone
    targets: [phone-1]
  - text: some water
    targets: [glass-1]
  - text: the earplugs
    targets: [case-1]
  - text: the candle
    targets: [candle-1]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.15, 0.30, 0.18]
  - id: phone-1
    category: phone
    position: [0.10, 0.15, 0.005]
    state: charging
  - id: glass-1
    category: glass
    position: [0.00, 0.35, 0.06]
    contents: water
  - id: bottle-1
    category: pill bottle
    position: [0.12, 0.35, 0.04]
    color: white
    contents: vitamins
  - id: bottle-2
    category: pill bottle
    position: [0.18, 0.33, 0.04]
    color: orange
    contents: headache pills
  - id: book-1
    category: book
    position: [-0.10, 0.12, 0.015]
    state: face down
  - id: case-1
    category: case
    position: [0.20, 0.15, 0.01]
    contents: earplugs
  - id: candle-1
    category: candle
    position: [-0.20, 0.45, 0.05]
    scent: lavender
