name: r9a-terse-list-office
batch: "reading-r9a"
style: "terse-list"
description: >
  Laptop. Stapler. 3 pens, blue, blue, red. Notepad, yellow. Coffee cup, empty. Phone charger.
  Paperclips in a dish.
requests:
  - text: hand me a blue pen
    targets: [pen-1, pen-2]
  - text: the red pen
    targets: [pen-3]
  - text: something to write with
    targets: [pen-1, pen-2, pen-3]
  - text: the stapler
    targets: [stapler-1]
  - text: my cup
    targets: [cup-1]
  - text: the dish with the paperclips
    targets: [dish-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.40, 0.01]
  - id: stapler-1
    category: stapler
    position: [-0.40, 0.30, 0.03]
  - id: pen-1
    category: pen
    position: [0.30, 0.15, 0.01]
    color: blue
  - id: pen-2
    category: pen
    position: [0.33, 0.15, 0.01]
    color: blue
  - id: pen-3
    category: pen
    position: [0.36, 0.15, 0.01]
    color: red
  - id: notepad-1
    category: notepad
    position: [0.20, 0.20, 0.01]
    color: yellow
  - id: cup-1
    category: coffee cup
    position: [0.45, 0.35, 0.05]
    state: empty
  - id: charger-1
    category: phone charger
    position: [-0.25, 0.50, 0.01]
  - id: dish-1
    category: dish
    position: [-0.30, 0.10, 0.01]
    contents: paperclips
