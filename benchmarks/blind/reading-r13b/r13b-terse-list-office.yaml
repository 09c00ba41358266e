name: r13b-terse-list-office
batch: "reading-r13b"
style: "terse-list"
description: >
  laptop. stapler. two pens, one of them red. yellow notepad. half-full coffee
  cup. dish of paper clips. phone charger.
requests:
  - text: hand me a pen
    targets: [pen-1, pen-2]
  - text: the red pen
    targets: [pen-1]
  - text: can I have my coffee
    targets: [cup-1]
  - text: I need a paper clip
    targets: [dish-1]
  - text: pass the notepad
    targets: [notepad-1]
  - text: my charger
    targets: [charger-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.00, 0.45, 0.01]
  - id: stapler-1
    category: stapler
    position: [0.45, 0.50, 0.03]
  - id: pen-1
    category: pen
    position: [0.30, 0.20, 0.01]
    color: red
  - id: pen-2
    category: pen
    position: [0.34, 0.21, 0.01]
  - id: notepad-1
    category: notepad
    position: [0.25, 0.30, 0.01]
    color: yellow
  - id: cup-1
    category: cup
    position: [-0.35, 0.30, 0.05]
    contents: coffee
    state: half-full
  - id: dish-1
    category: dish
    position: [-0.40, 0.55, 0.02]
    contents: paper clips
  - id: charger-1
    category: charger
    position: [-0.20, 0.60, 0.01]
    kind: phone
