name: r11a-typos-dressing-table
batch: "reading-r11a"
style: "typos"
description: >
  On my dresing table ther's a hairbrush, three lipsticks (a red one, a pink one, and a
  nude one with the lid mising), a perfum bottle, my jewlery box with my gold ring
  inside it, a hand mirorr and a candel in a glass jar.
requests:
  - text: "the red lipstick"
    targets: [lipstick-1]
  - text: "a lipstick"
    targets: [lipstick-1, lipstick-2, lipstick-3]
  - text: "the one with no lid"
    targets: [lipstick-3]
  - text: "my ring"
    targets: [ring-1]
  - text: "the perfume"
    targets: [bottle-1]
  - text: "the hand mirror"
    targets: [mirror-1]
objects:
  - id: hairbrush-1
    category: hairbrush
    position: [-0.4, 0.3, 0.02]
  - id: lipstick-1
    category: lipstick
    position: [-0.15, 0.2, 0.035]
    color: red
  - id: lipstick-2
    category: lipstick
    position: [-0.11, 0.2, 0.035]
    color: pink
  - id: lipstick-3
    category: lipstick
    position: [-0.07, 0.2, 0.035]
    color: nude
    state: lid missing
  - id: bottle-1
    category: bottle
    position: [0.1, 0.55, 0.06]
    contents: perfume
  - id: box-1
    category: jewellery box
    position: [0.35, 0.5, 0.04]
  - id: ring-1
    category: ring
    position: [0.35, 0.5, 0.03]
    in: box-1
    material: gold
  - id: mirror-1
    category: mirror
    position: [0.2, 0.2, 0.01]
    kind: hand
  - id: jar-1
    category: jar
    position: [-0.25, 0.6, 0.05]
    material: glass
  - id: candle-1
    category: candle
    position: [-0.25, 0.6, 0.04]
    in: jar-1
