name: r9a-digits-workshop
batch: "reading-r9a"
style: "digits"
description: >
  On the bench: 5 clamps, 2 of them orange and 3 blue. 10mm and 13mm spanners side by side, the 10 on
  the left. 1 spirit level. A couple of pencils behind the level. 3 sheets of sandpaper, 80 grit.
requests:
  - text: the 13mm spanner
    targets: [spanner-2]
  - text: an orange clamp
    targets: [clamp-1, clamp-2]
  - text: a blue clamp
    targets: [clamp-3, clamp-4, clamp-5]
  - text: a pencil
    targets: [pencil-1, pencil-2]
  - text: the spirit level
    targets: [level-1]
  - text: a 19mm spanner
    targets: []
objects:
  - id: clamp-1
    category: clamp
    position: [-0.50, 0.20, 0.03]
    color: orange
  - id: clamp-2
    category: clamp
    position: [-0.42, 0.20, 0.03]
    color: orange
  - id: clamp-3
    category: clamp
    position: [-0.34, 0.20, 0.03]
    color: blue
  - id: clamp-4
    category: clamp
    position: [-0.26, 0.20, 0.03]
    color: blue
  - id: clamp-5
    category: clamp
    position: [-0.18, 0.20, 0.03]
    color: blue
  - id: spanner-1
    category: spanner
    position: [0.10, 0.15, 0.01]
    size: 10
  - id: spanner-2
    category: spanner
    position: [0.16, 0.15, 0.01]
    size: 13
  - id: level-1
    category: spirit level
    position: [0.10, 0.40, 0.02]
  - id: pencil-1
    category: pencil
    position: [0.05, 0.50, 0.01]
  - id: pencil-2
    category: pencil
    position: [0.12, 0.50, 0.01]
  - id: sand-1
    category: sandpaper
    position: [0.45, 0.30, 0.001]
    grit: "80"
  - id: sand-2
    category: sandpaper
    position: [0.45, 0.45, 0.001]
    grit: "80"
  - id: sand-3
    category: sandpaper
    position: [0.45, 0.60, 0.001]
    grit: "80"
