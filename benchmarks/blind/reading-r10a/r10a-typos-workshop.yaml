name: r10a-typos-workshop
batch: "reading-r10a"
style: "typos"
description: >
  Werkbench: hamer on the left, a box of nials, two screwdrivers (one flat, one phillps), a
  yelow spirit levle along the back, some sandpapper, and two peices of wood glued togther on
  the right with a clamp sat on top of them to hold it while it dries.
requests:
  - text: the phillips screwdriver
    targets: [screwdriver-2]
  - text: a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: the nails
    targets: [box-1]
  - text: the spirit level
    targets: [level-1]
  - text: hammer
    targets: [hammer-1]
  - text: the bottom piece of wood
    targets: [wood-1]
  - text: sandpaper
    targets: [sandpaper-1]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.45, 0.3, 0.02]
  - id: box-1
    category: box
    position: [-0.2, 0.45, 0.03]
    contents: nails
  - id: screwdriver-1
    category: screwdriver
    position: [-0.1, 0.2, 0.012]
    kind: flat
  - id: screwdriver-2
    category: screwdriver
    position: [0.0, 0.2, 0.012]
    kind: phillips
  - id: level-1
    category: spirit level
    position: [0.0, 0.72, 0.02]
    color: yellow
  - id: sandpaper-1
    category: sandpaper
    position: [0.05, 0.45, 0.001]
  - id: wood-1
    category: piece of wood
    position: [0.35, 0.35, 0.01]
    state: glued
  - id: wood-2
    category: piece of wood
    position: [0.35, 0.35, 0.03]
    rests_on: wood-1
    state: glued
  - id: clamp-1
    category: clamp
    position: [0.35, 0.35, 0.06]
    rests_on: wood-2
