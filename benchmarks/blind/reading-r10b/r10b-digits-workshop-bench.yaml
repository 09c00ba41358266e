name: r10b-digits-workshop-bench
batch: "reading-r10b"
style: "digits"
description: >
  Bench has 1 hacksaw, 2 G-clamps, a pair of needle-nose pliers, 3 sheets of
  sandpaper (80, 120 and 240 grit, in that order left to right), a couple of
  paintbrushes, 1 tin of varnish with the lid on, and half a dozen wooden
  dowels lined up along the back.
requests:
  - text: the 240 sandpaper
    targets: [sandpaper-3]
  - text: the roughest sandpaper
    targets: [sandpaper-1]
  - text: pass me a clamp
    targets: [clamp-1, clamp-2]
  - text: a dowel
    targets: [dowel-1, dowel-2, dowel-3, dowel-4, dowel-5, dowel-6]
  - text: the pliers
    targets: [pliers-1]
  - text: the varnish
    targets: [tin-1]
  - text: a paintbrush
    targets: [brush-1, brush-2]
objects:
  - id: hacksaw-1
    category: hacksaw
    position: [-0.4, 0.2, 0.02]
  - id: clamp-1
    category: clamp
    position: [-0.4, 0.5, 0.03]
    kind: g-clamp
  - id: clamp-2
    category: clamp
    position: [-0.3, 0.5, 0.03]
    kind: g-clamp
  - id: pliers-1
    category: pliers
    position: [-0.15, 0.3, 0.01]
    kind: needle-nose
  - id: sandpaper-1
    category: sandpaper
    position: [0.0, 0.2, 0.001]
    grit: 80
  - id: sandpaper-2
    category: sandpaper
    position: [0.15, 0.2, 0.001]
    grit: 120
  - id: sandpaper-3
    category: sandpaper
    position: [0.3, 0.2, 0.001]
    grit: 240
  - id: brush-1
    category: paintbrush
    position: [0.3, 0.45, 0.01]
  - id: brush-2
    category: paintbrush
    position: [0.35, 0.45, 0.01]
  - id: tin-1
    category: tin
    position: [0.45, 0.6, 0.05]
    contents: varnish
    state: lid on
  - id: dowel-1
    category: dowel
    position: [-0.1, 0.75, 0.006]
    material: wooden
  - id: dowel-2
    category: dowel
    position: [-0.07, 0.75, 0.006]
    material: wooden
  - id: dowel-3
    category: dowel
    position: [-0.04, 0.75, 0.006]
    material: wooden
  - id: dowel-4
    category: dowel
    position: [-0.01, 0.75, 0.006]
    material: wooden
  - id: dowel-5
    category: dowel
    position: [0.02, 0.75, 0.006]
    material: wooden
  - id: dowel-6
    category: dowel
    position: [0.05, 0.75, 0.006]
    material: wooden
