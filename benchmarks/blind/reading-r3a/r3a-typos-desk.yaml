name: "r3a-typos-desk"
style: "typos"
batch: "reading-r3a"
description: >
  My desk rigth now: lap top in the midle, a mosue to the rigth of it, two coffe
  mugs on the left - one is empy, the other stil has coffe in it. My headphnes
  are on top of a pile of two notebooks at the back, and my desk lamp is at the
  back left, turnd on.
requests:
  - text: "the empty mug"
    targets: ["mug-1"]
  - text: "the mug with coffee in it"
    targets: ["mug-2"]
  - text: "the lamp"
    targets: ["lamp-1"]
  - text: "the bottom notebook"
    targets: ["nb-1"]
  - text: "my headphones"
    targets: ["headphones-1"]
objects:
  - id: "laptop-1"
    category: "laptop"
    position: [0.000, 0.350, 0.010]
  - id: "mouse-1"
    category: "mouse"
    position: [0.250, 0.350, 0.020]
  - id: "mug-1"
    category: "mug"
    position: [-0.350, 0.300, 0.050]
    state: "empty"
  - id: "mug-2"
    category: "mug"
    position: [-0.250, 0.300, 0.050]
    contents: "coffee"
  - id: "nb-1"
    category: "notebook"
    position: [0.150, 0.750, 0.010]
  - id: "nb-2"
    category: "notebook"
    position: [0.150, 0.750, 0.030]
    rests_on: "nb-1"
  - id: "headphones-1"
    category: "headphones"
    position: [0.150, 0.750, 0.070]
    rests_on: "nb-2"
  - id: "lamp-1"
    category: "desk lamp"
    position: [-0.400, 0.750, 0.200]
    state: "on"
