name: r6b-typos-garage
batch: "reading-r6b"
style: "typos"
description: >
  garage bench: a hamer, two screwdivers (one flat one, one cross head), a box
  of nials, tape mesure, a pair of pliars and a can of WD40 thats nearly emtpy.
  Theres also a torch, the yelow one, and some sandpaper, three sheets in a pile
  at the front.
requests:
  - text: the cross head screwdriver
    targets: [screwdriver-2]
  - text: a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: a sheet of sandpaper
    targets: [sandpaper-1, sandpaper-2, sandpaper-3]
  - text: the nails
    targets: [box-1]
  - text: the spirit level
    targets: []
  - text: the WD-40
    targets: [can-1]
  - text: the torch
    targets: [torch-1]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.45, 0.35, 0.02]
  - id: screwdriver-1
    category: screwdriver
    position: [-0.30, 0.35, 0.012]
    kind: flat
  - id: screwdriver-2
    category: screwdriver
    position: [-0.25, 0.37, 0.012]
    kind: cross head
  - id: box-1
    category: box
    position: [-0.05, 0.50, 0.03]
    contents: nails
  - id: tapemeasure-1
    category: tape measure
    position: [0.10, 0.45, 0.03]
  - id: pliers-1
    category: pliers
    position: [0.22, 0.40, 0.01]
  - id: can-1
    category: can
    position: [0.40, 0.55, 0.09]
    brand: wd-40
    state: nearly empty
  - id: torch-1
    category: torch
    position: [0.40, 0.30, 0.02]
    color: yellow
  - id: sandpaper-1
    category: sandpaper
    position: [0.00, 0.12, 0.001]
  - id: sandpaper-2
    category: sandpaper
    position: [0.00, 0.12, 0.002]
    rests_on: sandpaper-1
  - id: sandpaper-3
    category: sandpaper
    position: [0.00, 0.12, 0.003]
    rests_on: sandpaper-2
