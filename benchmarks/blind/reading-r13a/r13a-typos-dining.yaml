name: r13a-typos-dining
batch: "reading-r13a"
style: "typos"
description: >
  Teh dining tabel is all set. Big serving platter in the midle with the rost
  chicken on it, a jug of gravey beside it, two wine glases (one has a chip on
  teh rim), a salt celler, four forks and four knifes laid out at the places, a
  bowl of peas and a candel in a glass holder.
requests:
  - text: "the chiped glass"
    targets: [glass-2]
  - text: "a wine glass"
    targets: [glass-1, glass-2]
  - text: "a fork"
    targets: [fork-1, fork-2, fork-3, fork-4]
  - text: "the peas"
    targets: [bowl-1]
  - text: "chicken"
    targets: [chicken-1]
  - text: "the platter"
    targets: [platter-1]
  - text: "the candle"
    targets: [candle-1]
objects:
  - id: platter-1
    category: platter
    position: [0.00, 0.50, 0.015]
    size: big
  - id: chicken-1
    category: chicken
    position: [0.00, 0.50, 0.08]
    rests_on: platter-1
    state: roast
  - id: jug-1
    category: jug
    position: [0.20, 0.50, 0.06]
    contents: gravy
  - id: glass-1
    category: wine glass
    position: [-0.30, 0.30, 0.09]
  - id: glass-2
    category: wine glass
    position: [0.30, 0.30, 0.09]
    state: chipped
  - id: salt-1
    category: salt cellar
    position: [-0.15, 0.60, 0.03]
  - id: fork-1
    category: fork
    position: [-0.55, 0.12, 0.005]
  - id: knife-1
    category: knife
    position: [-0.35, 0.12, 0.005]
  - id: fork-2
    category: fork
    position: [-0.20, 0.12, 0.005]
  - id: knife-2
    category: knife
    position: [0.00, 0.12, 0.005]
  - id: fork-3
    category: fork
    position: [0.15, 0.12, 0.005]
  - id: knife-3
    category: knife
    position: [0.35, 0.12, 0.005]
  - id: fork-4
    category: fork
    position: [0.45, 0.12, 0.005]
  - id: knife-4
    category: knife
    position: [0.65, 0.12, 0.005]
  - id: bowl-1
    category: bowl
    position: [-0.25, 0.50, 0.04]
    contents: peas
  - id: holder-1
    category: candle holder
    position: [0.10, 0.75, 0.04]
    material: glass
  - id: candle-1
    category: candle
    position: [0.10, 0.75, 0.08]
    in: holder-1
