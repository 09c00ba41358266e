name: r6b-digits-office
batch: "reading-r6b"
style: "digits"
description: >
  Desk inventory. 3 black pens, 2 highlighters (1 yellow, 1 green), a couple of
  USB sticks, 1 stapler. 4 folders in a stack on the right: blue on the bottom,
  then 3 red ones. 1 mug that says WORLD'S OKAYEST BOSS, with 5 pencils stood
  up in it.
requests:
  - text: a red folder
    targets: [folder-2, folder-3, folder-4]
  - text: the blue folder
    targets: [folder-1]
  - text: a pencil
    targets: [pencil-1, pencil-2, pencil-3, pencil-4, pencil-5]
  - text: the green highlighter
    targets: [highlighter-2]
  - text: one of the USB sticks
    targets: [usb-1, usb-2]
  - text: the boss mug
    targets: [mug-1]
  - text: a black pen
    targets: [pen-1, pen-2, pen-3]
objects:
  - id: pen-1
    category: pen
    position: [-0.40, 0.15, 0.005]
    color: black
  - id: pen-2
    category: pen
    position: [-0.36, 0.16, 0.005]
    color: black
  - id: pen-3
    category: pen
    position: [-0.32, 0.15, 0.005]
    color: black
  - id: highlighter-1
    category: highlighter
    position: [-0.20, 0.20, 0.008]
    color: yellow
  - id: highlighter-2
    category: highlighter
    position: [-0.16, 0.21, 0.008]
    color: green
  - id: usb-1
    category: usb stick
    position: [0.00, 0.15, 0.004]
  - id: usb-2
    category: usb stick
    position: [0.04, 0.14, 0.004]
  - id: stapler-1
    category: stapler
    position: [-0.10, 0.45, 0.03]
  - id: folder-1
    category: folder
    position: [0.40, 0.35, 0.005]
    color: blue
  - id: folder-2
    category: folder
    position: [0.40, 0.35, 0.015]
    rests_on: folder-1
    color: red
  - id: folder-3
    category: folder
    position: [0.40, 0.35, 0.025]
    rests_on: folder-2
    color: red
  - id: folder-4
    category: folder
    position: [0.40, 0.35, 0.035]
    rests_on: folder-3
    color: red
  - id: mug-1
    category: mug
    position: [0.10, 0.50, 0.05]
    text: "world's okayest boss"
  - id: pencil-1
    category: pencil
    position: [0.09, 0.49, 0.09]
    in: mug-1
  - id: pencil-2
    category: pencil
    position: [0.11, 0.49, 0.09]
    in: mug-1
  - id: pencil-3
    category: pencil
    position: [0.10, 0.51, 0.09]
    in: mug-1
  - id: pencil-4
    category: pencil
    position: [0.09, 0.51, 0.09]
    in: mug-1
  - id: pencil-5
    category: pencil
    position: [0.11, 0.51, 0.09]
    in: mug-1
