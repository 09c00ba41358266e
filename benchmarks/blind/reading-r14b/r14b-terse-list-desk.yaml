name: r14b-terse-list-desk
batch: "reading-r14b"
style: "terse-list"
description: >-
  laptop, black stapler, two pens, notepad, empty coffee mug, phone charger, calculator
requests:
  - text: hand me a pen
    targets: [pen-1, pen-2]
  - text: the stapler
    targets: [stapler-1]
  - text: can I have the mug
    targets: [mug-1]
  - text: grab me a pencil
    targets: []
  - text: calculator please
    targets: [calculator-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.40, 0.01]
  - id: stapler-1
    category: stapler
    position: [-0.35, 0.30, 0.03]
    color: black
  - id: pen-1
    category: pen
    position: [0.28, 0.20, 0.005]
  - id: pen-2
    category: pen
    position: [0.32, 0.22, 0.005]
  - id: notepad-1
    category: notepad
    position: [-0.25, 0.15, 0.005]
  - id: mug-1
    category: mug
    position: [0.40, 0.45, 0.05]
    contents: coffee
    state: empty
  - id: charger-1
    category: phone charger
    position: [0.20, 0.60, 0.01]
  - id: calculator-1
    category: calculator
    position: [-0.45, 0.50, 0.01]
