name: r10a-typos-bedside
batch: "reading-r10a"
style: "typos"
description: >
  On the nighstand theres a lamp with a white shade, my phone (its chargin), a glas of water
  half emty, the paperback im half way thru, an alram clock, and a litle dish with my two
  rings in it.
requests:
  - text: my phone
    targets: [phone-1]
  - text: the water
    targets: [glass-1]
  - text: a ring
    targets: [ring-1, ring-2]
  - text: the book I'm reading
    targets: [book-1]
  - text: the alarm clock
    targets: [clock-1]
  - text: the little dish
    targets: [dish-1]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.15, 0.55, 0.2]
    shade: white
  - id: phone-1
    category: phone
    position: [0.15, 0.4, 0.005]
    state: charging
  - id: glass-1
    category: glass
    position: [0.2, 0.15, 0.06]
    contents: water
    state: half empty
  - id: book-1
    category: book
    position: [-0.1, 0.2, 0.015]
    kind: paperback
    state: half read
  - id: clock-1
    category: alarm clock
    position: [0.2, 0.6, 0.05]
  - id: dish-1
    category: dish
    position: [-0.25, 0.3, 0.01]
  - id: ring-1
    category: ring
    position: [-0.26, 0.3, 0.015]
    in: dish-1
  - id: ring-2
    category: ring
    position: [-0.24, 0.31, 0.015]
    in: dish-1
