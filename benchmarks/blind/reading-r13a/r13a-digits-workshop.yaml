name: r13a-digits-workshop
batch: "reading-r13a"
style: "digits"
description: >
  Workbench in the garage has 2 hammers on the left, the bigger one with a
  yellow handle. 3 pencils lying near the front, a couple of C-clamps, 1 spirit
  level along the back. Half a dozen sheets of sandpaper in a pile in the
  middle. 1 cordless drill with the battery out, and 2 batteries next to it on
  the right.
requests:
  - text: "the big hammer"
    targets: [hammer-1]
  - text: "the hammer with the yellow handle"
    targets: [hammer-1]
  - text: "a pencil"
    targets: [pencil-1, pencil-2, pencil-3]
  - text: "hand me a battery"
    targets: [battery-1, battery-2]
  - text: "the top sheet of sandpaper"
    targets: [sheet-6]
  - text: "a tape measure"
    targets: []
  - text: "a clamp"
    targets: [clamp-1, clamp-2]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.50, 0.30, 0.02]
    size: 2
    handle: yellow
  - id: hammer-2
    category: hammer
    position: [-0.45, 0.15, 0.015]
    size: 1
  - id: pencil-1
    category: pencil
    position: [-0.25, 0.20, 0.005]
  - id: pencil-2
    category: pencil
    position: [-0.22, 0.21, 0.005]
  - id: pencil-3
    category: pencil
    position: [-0.19, 0.19, 0.005]
  - id: clamp-1
    category: clamp
    position: [-0.20, 0.45, 0.04]
    kind: c-clamp
  - id: clamp-2
    category: clamp
    position: [-0.12, 0.45, 0.04]
    kind: c-clamp
  - id: level-1
    category: spirit level
    position: [0.00, 0.72, 0.02]
  - id: sheet-1
    category: sandpaper
    position: [0.05, 0.35, 0.001]
  - id: sheet-2
    category: sandpaper
    position: [0.05, 0.35, 0.003]
    rests_on: sheet-1
  - id: sheet-3
    category: sandpaper
    position: [0.05, 0.35, 0.005]
    rests_on: sheet-2
  - id: sheet-4
    category: sandpaper
    position: [0.05, 0.35, 0.007]
    rests_on: sheet-3
  - id: sheet-5
    category: sandpaper
    position: [0.05, 0.35, 0.009]
    rests_on: sheet-4
  - id: sheet-6
    category: sandpaper
    position: [0.05, 0.35, 0.011]
    rests_on: sheet-5
  - id: drill-1
    category: drill
    position: [0.35, 0.40, 0.10]
    kind: cordless
    state: battery out
  - id: battery-1
    category: battery
    position: [0.50, 0.35, 0.03]
  - id: battery-2
    category: battery
    position: [0.52, 0.45, 0.03]
