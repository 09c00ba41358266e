name: r13a-terse-list-desk
batch: "reading-r13a"
style: "terse-list"
description: >
  Office desk: laptop, stapler, three pens (two blue, one red), notepad,
  coffee cup - empty, phone charger, ruler, scissors.
requests:
  - text: "a blue pen"
    targets: [pen-1, pen-2]
  - text: "the red pen"
    targets: [pen-3]
  - text: "give me a pen"
    targets: [pen-1, pen-2, pen-3]
  - text: "the coffee cup"
    targets: [cup-1]
  - text: "hand me a highlighter"
    targets: []
  - text: "scissors"
    targets: [scissors-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.00, 0.40, 0.01]
  - id: stapler-1
    category: stapler
    position: [-0.40, 0.35, 0.03]
  - id: pen-1
    category: pen
    position: [0.28, 0.20, 0.01]
    color: blue
  - id: pen-2
    category: pen
    position: [0.31, 0.21, 0.01]
    color: blue
  - id: pen-3
    category: pen
    position: [0.34, 0.22, 0.01]
    color: red
  - id: notepad-1
    category: notepad
    position: [0.30, 0.35, 0.01]
  - id: cup-1
    category: coffee cup
    position: [-0.30, 0.55, 0.05]
    state: empty
  - id: charger-1
    category: charger
    position: [0.45, 0.60, 0.01]
    kind: phone charger
  - id: ruler-1
    category: ruler
    position: [-0.10, 0.12, 0.005]
  - id: scissors-1
    category: scissors
    position: [-0.42, 0.15, 0.01]
