name: "r2-ops-pantry-tins"
batch: "reading-r2"
style: "operator-notes"
description: "Inventory check, kitchen counter. Twelve tins in a 3 x 4 grid: first row 0.30 m out, rows 0.10 m apart going back, columns 0.10 m apart, grid centred on x = 0. Front row: chopped tomatoes. Middle row: chickpeas. Back row: coconut milk. Leftmost tin of the front row and leftmost tin of the middle row are dented; back-left one is fine. Can opener 0.20 m right of the front-right tin. Folded shopping bag 0.40 m left of the grid."
requests:
  - text: "a tin of chickpeas"
    targets: ["tin-r2c1", "tin-r2c2", "tin-r2c3", "tin-r2c4"]
  - text: "the dented tin of tomatoes"
    targets: ["tin-r1c1"]
  - text: "something to open a tin with"
    targets: ["opener-1"]
  - text: "the tin at the back right"
    targets: ["tin-r3c4"]
objects:
  - id: "tin-r1c1"
    category: "tin"
    position: [-0.15, 0.3, 0.06]
    contents: "chopped tomato"
    state: "dented"
  - id: "tin-r1c2"
    category: "tin"
    position: [-0.05, 0.3, 0.06]
    contents: "chopped tomato"
  - id: "tin-r1c3"
    category: "tin"
    position: [0.05, 0.3, 0.06]
    contents: "chopped tomato"
  - id: "tin-r1c4"
    category: "tin"
    position: [0.15, 0.3, 0.06]
    contents: "chopped tomato"
  - id: "tin-r2c1"
    category: "tin"
    position: [-0.15, 0.4, 0.06]
    contents: "chickpea"
    state: "dented"
  - id: "tin-r2c2"
    category: "tin"
    position: [-0.05, 0.4, 0.06]
    contents: "chickpea"
  - id: "tin-r2c3"
    category: "tin"
    position: [0.05, 0.4, 0.06]
    contents: "chickpea"
  - id: "tin-r2c4"
    category: "tin"
    position: [0.15, 0.4, 0.06]
    contents: "chickpea"
  - id: "tin-r3c1"
    category: "tin"
    position: [-0.15, 0.5, 0.06]
    contents: "coconut milk"
  - id: "tin-r3c2"
    category: "tin"
    position: [-0.05, 0.5, 0.06]
    contents: "coconut milk"
  - id: "tin-r3c3"
    category: "tin"
    position: [0.05, 0.5, 0.06]
    contents: "coconut milk"
  - id: "tin-r3c4"
    category: "tin"
    position: [0.15, 0.5, 0.06]
    contents: "coconut milk"
  - id: "opener-1"
    category: "can opener"
    position: [0.35, 0.3, 0.015]
  - id: "bag-1"
    category: "shopping bag"
    position: [-0.55, 0.4, 0.01]
    state: "folded"
