name: r13b-digits-office
batch: "reading-r13b"
style: "digits"
description: >
  Tipped the desk drawer out, so now there's: 3 highlighters (2 yellow, 1 pink), 1
  pair of scissors, 2 USB sticks, a couple of rubber bands, a box of 1000 staples
  and 4 AA batteries, still in a row where they rolled to the back.
requests:
  - text: a yellow highlighter
    targets: [hl-1, hl-2]
  - text: the pink highlighter
    targets: [hl-3]
  - text: a battery
    targets: [battery-1, battery-2, battery-3, battery-4]
  - text: the scissors
    targets: [scissors-1]
  - text: one of the USB sticks
    targets: [usb-1, usb-2]
  - text: the staples
    targets: [box-1]
  - text: a red pen
    targets: []
objects:
  - id: hl-1
    category: highlighter
    position: [-0.40, 0.20, 0.01]
    color: yellow
  - id: hl-2
    category: highlighter
    position: [-0.35, 0.22, 0.01]
    color: yellow
  - id: hl-3
    category: highlighter
    position: [-0.30, 0.18, 0.01]
    color: pink
  - id: scissors-1
    category: scissors
    position: [-0.10, 0.25, 0.01]
  - id: usb-1
    category: usb stick
    position: [0.10, 0.20, 0.005]
  - id: usb-2
    category: usb stick
    position: [0.15, 0.22, 0.005]
  - id: band-1
    category: rubber band
    position: [0.30, 0.30, 0.002]
  - id: band-2
    category: rubber band
    position: [0.33, 0.27, 0.002]
  - id: box-1
    category: box
    position: [0.45, 0.20, 0.01]
    contents: staples
  - id: battery-1
    category: battery
    position: [-0.10, 0.65, 0.007]
    kind: aa
  - id: battery-2
    category: battery
    position: [-0.05, 0.65, 0.007]
    kind: aa
  - id: battery-3
    category: battery
    position: [0.00, 0.65, 0.007]
    kind: aa
  - id: battery-4
    category: battery
    position: [0.05, 0.65, 0.007]
    kind: aa
