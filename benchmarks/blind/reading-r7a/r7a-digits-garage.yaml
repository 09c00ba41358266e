name: r7a-digits-garage
batch: "reading-r7a"
style: "digits"
description: >
  Garage bench: 5 screwdrivers lined up along the front (3 flathead then 2 Phillips), a couple of hammers at the back, a pair of pliers, 1 tape measure and a jam jar with about 30 nails in it.
requests:
  - text: a Phillips screwdriver
    targets: [screwdriver-4, screwdriver-5]
  - text: grab me a screwdriver
    targets: [screwdriver-1, screwdriver-2, screwdriver-3, screwdriver-4, screwdriver-5]
  - text: a hammer
    targets: [hammer-1, hammer-2]
  - text: the pliers
    targets: [pliers-1]
  - text: the nails
    targets: [jar-1]
  - text: a flathead
    targets: [screwdriver-1, screwdriver-2, screwdriver-3]
objects:
  - id: screwdriver-1
    category: screwdriver
    kind: flathead
    position: [-0.40, 0.10, 0.015]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    position: [-0.32, 0.10, 0.015]
  - id: screwdriver-3
    category: screwdriver
    kind: flathead
    position: [-0.24, 0.10, 0.015]
  - id: screwdriver-4
    category: screwdriver
    kind: phillips
    position: [-0.16, 0.10, 0.015]
  - id: screwdriver-5
    category: screwdriver
    kind: phillips
    position: [-0.08, 0.10, 0.015]
  - id: hammer-1
    category: hammer
    position: [-0.20, 0.65, 0.02]
  - id: hammer-2
    category: hammer
    position: [0.10, 0.65, 0.02]
  - id: pliers-1
    category: pliers
    position: [0.25, 0.35, 0.01]
  - id: tape-1
    category: tape measure
    position: [0.40, 0.30, 0.03]
  - id: jar-1
    category: jar
    kind: jam
    contents: nails
    position: [0.45, 0.60, 0.06]
