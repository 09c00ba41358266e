name: r11a-digits-classroom
batch: "reading-r11a"
style: "digits"
description: >
  Teacher's desk: 1 mug with a dozen pencils in it, 2 highlighters (1 yellow, 1 pink),
  a pair of scissors, 3 USB sticks - 1 red and 2 black - and a couple of AA batteries.
requests:
  - text: "the pink highlighter"
    targets: [highlighter-2]
  - text: "a highlighter"
    targets: [highlighter-1, highlighter-2]
  - text: "the red USB stick"
    targets: [usb-1]
  - text: "one of the black USB sticks"
    targets: [usb-2, usb-3]
  - text: "a pencil"
    targets: [pencil-1, pencil-2, pencil-3, pencil-4, pencil-5, pencil-6, pencil-7, pencil-8, pencil-9, pencil-10, pencil-11, pencil-12]
  - text: "the scissors"
    targets: [scissors-1]
  - text: "a battery"
    targets: [battery-1, battery-2]
objects:
  - id: mug-1
    category: mug
    position: [-0.35, 0.5, 0.05]
  - id: pencil-1
    category: pencil
    position: [-0.366, 0.5, 0.1]
    in: mug-1
  - id: pencil-2
    category: pencil
    position: [-0.362, 0.5, 0.1]
    in: mug-1
  - id: pencil-3
    category: pencil
    position: [-0.358, 0.5, 0.1]
    in: mug-1
  - id: pencil-4
    category: pencil
    position: [-0.354, 0.5, 0.1]
    in: mug-1
  - id: pencil-5
    category: pencil
    position: [-0.35, 0.5, 0.1]
    in: mug-1
  - id: pencil-6
    category: pencil
    position: [-0.346, 0.5, 0.1]
    in: mug-1
  - id: pencil-7
    category: pencil
    position: [-0.342, 0.5, 0.1]
    in: mug-1
  - id: pencil-8
    category: pencil
    position: [-0.338, 0.5, 0.1]
    in: mug-1
  - id: pencil-9
    category: pencil
    position: [-0.334, 0.5, 0.1]
    in: mug-1
  - id: pencil-10
    category: pencil
    position: [-0.33, 0.5, 0.1]
    in: mug-1
  - id: pencil-11
    category: pencil
    position: [-0.326, 0.5, 0.1]
    in: mug-1
  - id: pencil-12
    category: pencil
    position: [-0.322, 0.5, 0.1]
    in: mug-1
  - id: highlighter-1
    category: highlighter
    position: [-0.1, 0.25, 0.01]
    color: yellow
  - id: highlighter-2
    category: highlighter
    position: [-0.05, 0.27, 0.01]
    color: pink
  - id: scissors-1
    category: scissors
    position: [0.15, 0.2, 0.008]
  - id: usb-1
    category: usb stick
    position: [0.3, 0.4, 0.005]
    color: red
  - id: usb-2
    category: usb stick
    position: [0.35, 0.42, 0.005]
    color: black
  - id: usb-3
    category: usb stick
    position: [0.4, 0.38, 0.005]
    color: black
  - id: battery-1
    category: battery
    position: [0.1, 0.6, 0.007]
    kind: aa
  - id: battery-2
    category: battery
    position: [0.13, 0.6, 0.007]
    kind: aa
