name: r12a-typos-dressing-table
batch: "reading-r12a"
style: "typos"
description: >
  My dresing table is a bit of a mes tbh. Theres my jewlery box at the back
  with a neckalce and two earings in it, a hairbrush, three lipsticks (red,
  red and a pinkish one), a bottle of perfum and a small mirrror propped up on
  the left. Oh and a black hair tie somwhere near the front.
requests:
  - text: a red lipstick
    targets: [lipstick-1, lipstick-2]
  - text: the pink lipstick
    targets: [lipstick-3]
  - text: give me an earring
    targets: [earring-1, earring-2]
  - text: my necklace
    targets: [necklace-1]
  - text: the hair tie
    targets: [tie-1]
  - text: the perfume
    targets: [bottle-1]
objects:
  - id: box-1
    category: jewellery box
    position: [0.0, 0.6, 0.05]
  - id: necklace-1
    category: necklace
    position: [-0.03, 0.6, 0.03]
    in: box-1
  - id: earring-1
    category: earring
    position: [0.03, 0.59, 0.03]
    in: box-1
  - id: earring-2
    category: earring
    position: [0.04, 0.61, 0.03]
    in: box-1
  - id: hairbrush-1
    category: hairbrush
    position: [0.3, 0.3, 0.02]
  - id: lipstick-1
    category: lipstick
    position: [0.1, 0.3, 0.035]
    color: red
  - id: lipstick-2
    category: lipstick
    position: [0.14, 0.3, 0.035]
    color: red
  - id: lipstick-3
    category: lipstick
    position: [0.18, 0.3, 0.035]
    color: pinkish
  - id: bottle-1
    category: bottle
    position: [0.35, 0.55, 0.06]
    contents: perfume
  - id: mirror-1
    category: mirror
    position: [-0.4, 0.5, 0.12]
  - id: tie-1
    category: hair tie
    position: [0.0, 0.1, 0.003]
    color: black
