name: r12a-terse-list-desk
batch: "reading-r12a"
style: "terse-list"
description: >
  Closed laptop, stapler, three pens (two blue, one red), yellow notepad,
  mug of cold coffee, desk lamp switched off.
requests:
  - text: give me a pen
    targets: [pen-1, pen-2, pen-3]
  - text: the red pen please
    targets: [pen-3]
  - text: can I have a blue pen
    targets: [pen-1, pen-2]
  - text: pass me my coffee
    targets: [mug-1]
  - text: hand me the stapler
    targets: [stapler-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.38, 0.01]
    state: closed
  - id: stapler-1
    category: stapler
    position: [0.36, 0.3, 0.03]
  - id: pen-1
    category: pen
    position: [0.22, 0.12, 0.005]
    color: blue
  - id: pen-2
    category: pen
    position: [0.26, 0.13, 0.005]
    color: blue
  - id: pen-3
    category: pen
    position: [0.31, 0.11, 0.005]
    color: red
  - id: notepad-1
    category: notepad
    position: [-0.3, 0.15, 0.005]
    color: yellow
  - id: mug-1
    category: mug
    position: [-0.42, 0.32, 0.05]
    contents: coffee
    state: cold
  - id: lamp-1
    category: desk lamp
    position: [-0.5, 0.66, 0.2]
    state: "off"
