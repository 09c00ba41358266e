name: r7b-digits-office-supplies
batch: "reading-r7b"
style: "digits"
description: >
  Supply table by the printer: 4 pens (2 red, 2 black), a dozen pencils
  standing in a mug, 3 notebooks (blue, blue, yellow), a pair of scissors and
  a couple of USB sticks.
requests:
  - text: a red pen
    targets: [pen-1, pen-2]
  - text: grab me a pencil
    targets: [pencil-1, pencil-2, pencil-3, pencil-4, pencil-5, pencil-6, pencil-7, pencil-8, pencil-9, pencil-10, pencil-11, pencil-12]
  - text: the yellow notebook
    targets: [notebook-3]
  - text: a USB stick
    targets: [usb-1, usb-2]
  - text: the stapler
    targets: []
  - text: a pair of scissors
    targets: [scissors-1]
objects:
  - id: pen-1
    category: pen
    position: [-0.40, 0.20, 0.005]
    color: red
  - id: pen-2
    category: pen
    position: [-0.36, 0.20, 0.005]
    color: red
  - id: pen-3
    category: pen
    position: [-0.32, 0.20, 0.005]
    color: black
  - id: pen-4
    category: pen
    position: [-0.28, 0.20, 0.005]
    color: black
  - id: mug-1
    category: mug
    position: [0.0, 0.50, 0.05]
  - id: pencil-1
    category: pencil
    position: [0.017, 0.510, 0.10]
    in: mug-1
  - id: pencil-2
    category: pencil
    position: [0.010, 0.517, 0.10]
    in: mug-1
  - id: pencil-3
    category: pencil
    position: [0.000, 0.520, 0.10]
    in: mug-1
  - id: pencil-4
    category: pencil
    position: [-0.010, 0.517, 0.10]
    in: mug-1
  - id: pencil-5
    category: pencil
    position: [-0.017, 0.510, 0.10]
    in: mug-1
  - id: pencil-6
    category: pencil
    position: [-0.020, 0.500, 0.10]
    in: mug-1
  - id: pencil-7
    category: pencil
    position: [-0.017, 0.490, 0.10]
    in: mug-1
  - id: pencil-8
    category: pencil
    position: [-0.010, 0.483, 0.10]
    in: mug-1
  - id: pencil-9
    category: pencil
    position: [-0.000, 0.480, 0.10]
    in: mug-1
  - id: pencil-10
    category: pencil
    position: [0.010, 0.483, 0.10]
    in: mug-1
  - id: pencil-11
    category: pencil
    position: [0.017, 0.490, 0.10]
    in: mug-1
  - id: pencil-12
    category: pencil
    position: [0.020, 0.500, 0.10]
    in: mug-1
  - id: notebook-1
    category: notebook
    position: [0.25, 0.30, 0.01]
    color: blue
  - id: notebook-2
    category: notebook
    position: [0.38, 0.30, 0.01]
    color: blue
  - id: notebook-3
    category: notebook
    position: [0.51, 0.30, 0.01]
    color: yellow
  - id: scissors-1
    category: scissors
    position: [-0.20, 0.55, 0.01]
  - id: usb-1
    category: usb stick
    position: [0.20, 0.65, 0.005]
  - id: usb-2
    category: usb stick
    position: [0.25, 0.66, 0.005]
