name: r11a-rows-grids-lab
batch: "reading-r11a"
style: "rows-grids"
description: >
  On the lab bench there's a rack with two rows of four test tubes. Front row, left to
  right: clear, clear, blue, clear. The back row is all yellow except the last one on
  the right, which is empty. A pipette lies to the left of the rack, and on its right
  there's a box of pipette tips and a marker.
requests:
  - text: "the blue tube"
    targets: [tube-f3]
  - text: "a yellow one"
    targets: [tube-b1, tube-b2, tube-b3]
  - text: "the empty tube"
    targets: [tube-b4]
  - text: "the second tube in the front row"
    targets: [tube-f2]
  - text: "a clear tube"
    targets: [tube-f1, tube-f2, tube-f4]
  - text: "the pipette"
    targets: [pipette-1]
  - text: "the tips"
    targets: [box-1]
objects:
  - id: rack-1
    category: test tube rack
    position: [0.0, 0.4, 0.04]
  - id: tube-f1
    category: test tube
    position: [-0.09, 0.37, 0.07]
    in: rack-1
    color: clear
  - id: tube-f2
    category: test tube
    position: [-0.03, 0.37, 0.07]
    in: rack-1
    color: clear
  - id: tube-f3
    category: test tube
    position: [0.03, 0.37, 0.07]
    in: rack-1
    color: blue
  - id: tube-f4
    category: test tube
    position: [0.09, 0.37, 0.07]
    in: rack-1
    color: clear
  - id: tube-b1
    category: test tube
    position: [-0.09, 0.43, 0.07]
    in: rack-1
    color: yellow
  - id: tube-b2
    category: test tube
    position: [-0.03, 0.43, 0.07]
    in: rack-1
    color: yellow
  - id: tube-b3
    category: test tube
    position: [0.03, 0.43, 0.07]
    in: rack-1
    color: yellow
  - id: tube-b4
    category: test tube
    position: [0.09, 0.43, 0.07]
    in: rack-1
    state: empty
  - id: pipette-1
    category: pipette
    position: [-0.3, 0.35, 0.015]
  - id: box-1
    category: box
    position: [0.3, 0.4, 0.03]
    contents: pipette tips
  - id: marker-1
    category: marker
    position: [0.4, 0.3, 0.008]
