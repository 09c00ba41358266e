name: r11a-typos-workshop
batch: "reading-r11a"
style: "typos"
description: >
  workbench: a cordless dril (the blue one), a box of nials, a hamer with a wooden
  handel, safty goggles, two clamps - the big one is red and the smal one is orange - and
  a peice of sandpaper. Theres also a tin of wood stian with the lid shut, and a
  paintbursh next to it thats still wet.
requests:
  - text: "the big clamp"
    targets: [clamp-1]
  - text: "a clamp"
    targets: [clamp-1, clamp-2]
  - text: "the nails"
    targets: [box-1]
  - text: "pass me the goggles"
    targets: [goggles-1]
  - text: "the wet brush"
    targets: [brush-1]
  - text: "the wood stain"
    targets: [tin-1]
objects:
  - id: drill-1
    category: drill
    position: [-0.4, 0.4, 0.1]
    kind: cordless
    color: blue
  - id: box-1
    category: box
    position: [-0.2, 0.55, 0.03]
    contents: nails
  - id: hammer-1
    category: hammer
    position: [-0.15, 0.2, 0.02]
    handle: wooden
  - id: goggles-1
    category: goggles
    position: [0.05, 0.6, 0.03]
    kind: safety
  - id: clamp-1
    category: clamp
    position: [0.2, 0.3, 0.04]
    color: red
    size: 2
  - id: clamp-2
    category: clamp
    position: [0.3, 0.25, 0.025]
    color: orange
    size: 1
  - id: sandpaper-1
    category: sandpaper
    position: [0.05, 0.15, 0.001]
  - id: tin-1
    category: tin
    position: [0.42, 0.55, 0.05]
    contents: wood stain
    state: shut
  - id: brush-1
    category: paintbrush
    position: [0.5, 0.45, 0.01]
    state: wet
