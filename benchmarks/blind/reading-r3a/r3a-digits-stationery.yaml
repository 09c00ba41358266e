name: "r3a-digits-stationery"
style: "digits"
batch: "reading-r3a"
description: >
  Desk inventory: 4 highlighters at the front left (2 yellow, 1 pink, 1 green),
  8 paper clips in a small dish in the middle, 1 stapler to the right of the
  dish, 2 glue sticks at the back left, 3 notebooks stacked on top of each other
  at the back right - bottom 1 red, middle 1 blue, top 1 grey.
requests:
  - text: "a yellow highlighter"
    targets: ["hl-1", "hl-2"]
  - text: "the green highlighter"
    targets: ["hl-4"]
  - text: "give me a paper clip"
    targets: ["clip-1", "clip-2", "clip-3", "clip-4", "clip-5", "clip-6", "clip-7", "clip-8"]
  - text: "the notebook at the bottom"
    targets: ["nb-1"]
  - text: "the blue notebook"
    targets: ["nb-2"]
objects:
  - id: "hl-1"
    category: "highlighter"
    position: [-0.400, 0.250, 0.010]
    color: "yellow"
  - id: "hl-2"
    category: "highlighter"
    position: [-0.350, 0.250, 0.010]
    color: "yellow"
  - id: "hl-3"
    category: "highlighter"
    position: [-0.300, 0.250, 0.010]
    color: "pink"
  - id: "hl-4"
    category: "highlighter"
    position: [-0.250, 0.250, 0.010]
    color: "green"
  - id: "dish-1"
    category: "dish"
    position: [0.000, 0.300, 0.015]
  - id: "clip-1"
    category: "paper clip"
    position: [-0.030, 0.290, 0.020]
    in: "dish-1"
  - id: "clip-2"
    category: "paper clip"
    position: [-0.010, 0.290, 0.020]
    in: "dish-1"
  - id: "clip-3"
    category: "paper clip"
    position: [0.010, 0.290, 0.020]
    in: "dish-1"
  - id: "clip-4"
    category: "paper clip"
    position: [0.030, 0.290, 0.020]
    in: "dish-1"
  - id: "clip-5"
    category: "paper clip"
    position: [-0.030, 0.310, 0.020]
    in: "dish-1"
  - id: "clip-6"
    category: "paper clip"
    position: [-0.010, 0.310, 0.020]
    in: "dish-1"
  - id: "clip-7"
    category: "paper clip"
    position: [0.010, 0.310, 0.020]
    in: "dish-1"
  - id: "clip-8"
    category: "paper clip"
    position: [0.030, 0.310, 0.020]
    in: "dish-1"
  - id: "stapler-1"
    category: "stapler"
    position: [0.200, 0.250, 0.030]
  - id: "glue-1"
    category: "glue stick"
    position: [-0.200, 0.600, 0.020]
  - id: "glue-2"
    category: "glue stick"
    position: [-0.150, 0.600, 0.020]
  - id: "nb-1"
    category: "notebook"
    position: [0.350, 0.650, 0.010]
    color: "red"
  - id: "nb-2"
    category: "notebook"
    position: [0.350, 0.650, 0.030]
    rests_on: "nb-1"
    color: "blue"
  - id: "nb-3"
    category: "notebook"
    position: [0.350, 0.650, 0.050]
    rests_on: "nb-2"
    color: "grey"
