name: r7b-stacks-piles-workshop
batch: "reading-r7b"
style: "stacks-piles"
description: >
  Stacked at the back of the workbench, from the bottom up: a grey toolbox, a
  smaller red toolbox, and a tin of wax on top. Next to that is a pile of four
  sandpaper sheets, coarse for the bottom two and fine for the top two. Then a
  tower of three paint cans: white, white, and a half-used blue one on top,
  with a brush lying across its lid.
requests:
  - text: the red toolbox
    targets: [toolbox-2]
  - text: a sheet of fine sandpaper
    targets: [sandpaper-3, sandpaper-4]
  - text: a white paint can
    targets: [can-1, can-2]
  - text: the blue paint
    targets: [can-3]
  - text: the brush
    targets: [brush-1]
  - text: the bigger toolbox
    targets: [toolbox-1]
  - text: the wax
    targets: [tin-1]
objects:
  - id: toolbox-1
    category: toolbox
    position: [-0.35, 0.55, 0.10]
    color: grey
    size: 2
  - id: toolbox-2
    category: toolbox
    position: [-0.35, 0.55, 0.27]
    rests_on: toolbox-1
    color: red
    size: 1
  - id: tin-1
    category: tin
    position: [-0.35, 0.55, 0.37]
    rests_on: toolbox-2
    contents: wax
  - id: sandpaper-1
    category: sandpaper
    position: [0.0, 0.50, 0.001]
    kind: coarse
  - id: sandpaper-2
    category: sandpaper
    position: [0.0, 0.50, 0.002]
    rests_on: sandpaper-1
    kind: coarse
  - id: sandpaper-3
    category: sandpaper
    position: [0.0, 0.50, 0.003]
    rests_on: sandpaper-2
    kind: fine
  - id: sandpaper-4
    category: sandpaper
    position: [0.0, 0.50, 0.004]
    rests_on: sandpaper-3
    kind: fine
  - id: can-1
    category: paint can
    position: [0.35, 0.55, 0.06]
    color: white
  - id: can-2
    category: paint can
    position: [0.35, 0.55, 0.18]
    rests_on: can-1
    color: white
  - id: can-3
    category: paint can
    position: [0.35, 0.55, 0.30]
    rests_on: can-2
    color: blue
    state: half-used
  - id: brush-1
    category: brush
    position: [0.35, 0.55, 0.37]
    rests_on: can-3
