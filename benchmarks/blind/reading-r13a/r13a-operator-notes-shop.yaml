name: r13a-operator-notes-shop
batch: "reading-r13a"
style: "operator-notes"
description: >
  Shop counter, seen from the customer side. Front row, left to right: card
  reader (black), small brass bell, paper bag folded shut with 1 loaf inside.
  Back row: cash register at back left; jar of mints, closed, centre back; 3
  receipt rolls stacked on top of each other at back right. Pen cup right of the
  receipt rolls, holding 2 pens: 1 blue, 1 black.
requests:
  - text: "the bottom receipt roll"
    targets: [roll-1]
  - text: "a receipt roll"
    targets: [roll-1, roll-2, roll-3]
  - text: "the bread"
    targets: [loaf-1]
  - text: "ring the bell - hand it here"
    targets: [bell-1]
  - text: "the black pen"
    targets: [pen-2]
  - text: "something black"
    targets: [reader-1, pen-2]
objects:
  - id: reader-1
    category: card reader
    position: [-0.35, 0.15, 0.02]
    color: black
  - id: bell-1
    category: bell
    position: [0.00, 0.15, 0.03]
    material: brass
    size: small
  - id: bag-1
    category: bag
    position: [0.35, 0.15, 0.06]
    material: paper
    state: closed
  - id: loaf-1
    category: loaf
    position: [0.35, 0.15, 0.06]
    in: bag-1
  - id: register-1
    category: cash register
    position: [-0.35, 0.50, 0.12]
  - id: jar-1
    category: jar
    position: [0.00, 0.50, 0.07]
    contents: mints
    state: closed
  - id: roll-1
    category: receipt roll
    position: [0.30, 0.50, 0.02]
  - id: roll-2
    category: receipt roll
    position: [0.30, 0.50, 0.06]
    rests_on: roll-1
  - id: roll-3
    category: receipt roll
    position: [0.30, 0.50, 0.10]
    rests_on: roll-2
  - id: cup-1
    category: pen cup
    position: [0.48, 0.50, 0.05]
  - id: pen-1
    category: pen
    position: [0.47, 0.50, 0.09]
    in: cup-1
    color: blue
  - id: pen-2
    category: pen
    position: [0.49, 0.50, 0.09]
    in: cup-1
    color: black
