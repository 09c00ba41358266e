name: r7a-terse-list-desk
batch: "reading-r7a"
style: "terse-list"
description: >
  desk - laptop, black stapler, three pens (two blue, one red), pad of sticky notes, empty coffee cup, phone charger, desk lamp
requests:
  - text: a blue pen
    targets: [pen-1, pen-2]
  - text: the red pen
    targets: [pen-3]
  - text: hand me the stapler
    targets: [stapler-1]
  - text: can you find me a pencil
    targets: []
  - text: any pen will do
    targets: [pen-1, pen-2, pen-3]
  - text: the charger
    targets: [charger-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.00, 0.35, 0.01]
  - id: stapler-1
    category: stapler
    color: black
    position: [-0.40, 0.25, 0.03]
  - id: pen-1
    category: pen
    color: blue
    position: [0.30, 0.12, 0.01]
  - id: pen-2
    category: pen
    color: blue
    position: [0.33, 0.14, 0.01]
  - id: pen-3
    category: pen
    color: red
    position: [0.36, 0.11, 0.01]
  - id: notes-1
    category: sticky notes
    position: [-0.30, 0.10, 0.01]
  - id: cup-1
    category: coffee cup
    state: empty
    position: [0.45, 0.40, 0.05]
  - id: charger-1
    category: charger
    kind: phone
    position: [0.40, 0.65, 0.01]
  - id: lamp-1
    category: lamp
    kind: desk
    position: [-0.45, 0.65, 0.20]
