name: r12a-stacks-piles-dining
batch: "reading-r12a"
style: "stacks-piles"
description: >
  At the left end of the dining table there's a stack of four plates. From the
  bottom up: a big white dinner plate, another white dinner plate, a blue side
  plate, and a small green saucer on top. Next to that is a tower of three
  grey bowls. Over on the right, two trays are stacked, a wooden one under a
  black plastic one, and the teapot is sitting on the black tray.
requests:
  - text: the saucer
    targets: [saucer-1]
  - text: can you get me the blue plate
    targets: [plate-3]
  - text: a white plate
    targets: [plate-1, plate-2]
  - text: the bottom bowl
    targets: [bowl-1]
  - text: a bowl
    targets: [bowl-1, bowl-2, bowl-3]
  - text: the wooden tray
    targets: [tray-1]
  - text: pass the teapot
    targets: [teapot-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.45, 0.4, 0.01]
    color: white
    kind: dinner plate
    size: 3
  - id: plate-2
    category: plate
    position: [-0.45, 0.4, 0.03]
    rests_on: plate-1
    color: white
    kind: dinner plate
    size: 3
  - id: plate-3
    category: plate
    position: [-0.45, 0.4, 0.05]
    rests_on: plate-2
    color: blue
    kind: side plate
    size: 2
  - id: saucer-1
    category: saucer
    position: [-0.45, 0.4, 0.065]
    rests_on: plate-3
    color: green
    size: 1
  - id: bowl-1
    category: bowl
    position: [-0.2, 0.4, 0.03]
    color: grey
  - id: bowl-2
    category: bowl
    position: [-0.2, 0.4, 0.06]
    rests_on: bowl-1
    color: grey
  - id: bowl-3
    category: bowl
    position: [-0.2, 0.4, 0.09]
    rests_on: bowl-2
    color: grey
  - id: tray-1
    category: tray
    position: [0.35, 0.4, 0.01]
    material: wooden
  - id: tray-2
    category: tray
    position: [0.35, 0.4, 0.03]
    rests_on: tray-1
    color: black
    material: plastic
  - id: teapot-1
    category: teapot
    position: [0.35, 0.4, 0.11]
    rests_on: tray-2
