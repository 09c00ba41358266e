name: r8b-typos-office
batch: "reading-r8b"
style: "typos"
description: >
  ok so my desk: the montior is at the back, keybaord infront of it, and a
  mouse pad with the mosue sitting on it to the rigth. two pens, one red one
  blakc. the staplr is out of staples. theres a coffe cup (empyt, sorry), my
  headphnes, a box of paperclips and a usb stick shaped like a cat lol
requests:
  - text: the red pen
    targets: [pen-1]
  - text: grab me a pen
    targets: [pen-1, pen-2]
  - text: the mouse pad
    targets: [mousepad-1]
  - text: the cat usb stick
    targets: [usb-stick-1]
  - text: a paperclip
    targets: [box-1]
  - text: pass the sellotape
    targets: []
objects:
  - id: monitor-1
    category: monitor
    position: [0.0, 0.65, 0.2]
  - id: keyboard-1
    category: keyboard
    position: [0.0, 0.35, 0.015]
  - id: mousepad-1
    category: mouse pad
    position: [0.35, 0.35, 0.002]
  - id: mouse-1
    category: mouse
    rests_on: mousepad-1
    position: [0.35, 0.35, 0.02]
  - id: pen-1
    category: pen
    color: red
    position: [-0.3, 0.2, 0.005]
  - id: pen-2
    category: pen
    color: black
    position: [-0.26, 0.2, 0.005]
  - id: stapler-1
    category: stapler
    state: out of staples
    position: [-0.4, 0.45, 0.03]
  - id: cup-1
    category: coffee cup
    state: empty
    position: [0.25, 0.55, 0.05]
  - id: headphones-1
    category: headphones
    position: [-0.35, 0.6, 0.03]
  - id: box-1
    category: box
    contents: paperclips
    position: [0.1, 0.15, 0.01]
  - id: usb-stick-1
    category: usb stick
    shape: cat
    position: [0.2, 0.12, 0.005]
