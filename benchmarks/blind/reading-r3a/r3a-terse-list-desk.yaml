name: "r3a-terse-list-desk"
style: "terse-list"
batch: "reading-r3a"
description: >
  laptop, mouse, stapler, three pens - two blue, one black - notepad, cup of
  coffee, phone. laptop in the middle, mouse on its right. rest along the back
  edge, left to right: stapler, pens, notepad, coffee, phone.
requests:
  - text: "hand me the black pen"
    targets: ["pen-3"]
  - text: "a pen please"
    targets: ["pen-1", "pen-2", "pen-3"]
  - text: "the thing on the right of the laptop"
    targets: ["mouse-1"]
  - text: "my coffee"
    targets: ["cup-1"]
  - text: "whatever's between the notepad and the phone"
    targets: ["cup-1"]
objects:
  - id: "laptop-1"
    category: "laptop"
    position: [0.00, 0.30, 0.01]
  - id: "mouse-1"
    category: "mouse"
    position: [0.25, 0.30, 0.02]
  - id: "stapler-1"
    category: "stapler"
    position: [-0.40, 0.70, 0.03]
  - id: "pen-1"
    category: "pen"
    position: [-0.25, 0.70, 0.01]
    color: "blue"
  - id: "pen-2"
    category: "pen"
    position: [-0.22, 0.70, 0.01]
    color: "blue"
  - id: "pen-3"
    category: "pen"
    position: [-0.19, 0.70, 0.01]
    color: "black"
  - id: "notepad-1"
    category: "notepad"
    position: [0.00, 0.70, 0.01]
  - id: "cup-1"
    category: "cup"
    position: [0.20, 0.70, 0.05]
    contents: "coffee"
  - id: "phone-1"
    category: "phone"
    position: [0.40, 0.70, 0.01]
