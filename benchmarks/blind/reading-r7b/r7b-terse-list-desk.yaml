name: r7b-terse-list-desk
batch: "reading-r7b"
style: "terse-list"
description: >
  Laptop, closed. Blue pen, black pen, stapler, a box of paperclips, mug,
  scissors, yellow notepad.
requests:
  - text: hand me a pen
    targets: [pen-1, pen-2]
  - text: the black pen please
    targets: [pen-2]
  - text: something to cut this with
    targets: [scissors-1]
  - text: the paperclips
    targets: [box-1]
  - text: pass me the highlighter
    targets: []
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.45, 0.01]
    state: closed
  - id: pen-1
    category: pen
    position: [0.30, 0.20, 0.005]
    color: blue
  - id: pen-2
    category: pen
    position: [0.36, 0.22, 0.005]
    color: black
  - id: stapler-1
    category: stapler
    position: [-0.35, 0.30, 0.03]
  - id: box-1
    category: box
    position: [-0.25, 0.52, 0.02]
    contents: paperclips
  - id: mug-1
    category: mug
    position: [0.42, 0.52, 0.05]
  - id: scissors-1
    category: scissors
    position: [-0.10, 0.15, 0.005]
  - id: notepad-1
    category: notepad
    position: [0.20, 0.62, 0.005]
    color: yellow
