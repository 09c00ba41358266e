name: g7a-vanity-table
batch: "grounding-r7a"
description: >
  A makeup vanity. There is a red MAC lipstick, a nude Maybelline lipstick, a
  tube of Maybelline mascara, a powder compact, a fluffy makeup brush, a hand
  mirror, a bottle of Chanel perfume, a bottle of acetone nail polish remover,
  a bottle of pink OPI nail polish, a bag of cotton pads, a hairbrush, a black
  hair tie, a tin of bobby pins and a bottle of Garnier micellar water.
requests:
  - kind: brand
    text: can you pass my Chanel?
    targets: [bottle-1]
  - kind: negation
    text: a lipstick that's not the red
    targets: [lipstick-2]
  - kind: need
    text: my hair keeps falling in my face while I do this
    targets: [tie-1, tin-1]
  - kind: use
    text: I need to get this old polish off my nails
    targets: [bottle-2]
  - kind: category
    text: grab me a lipstick
    targets: [lipstick-1, lipstick-2]
  - kind: alternative
    text: mascara or eyeliner, whichever's here
    targets: [mascara-1]
  - kind: reference
    text: that little round thing with the powder in it
    targets: [compact-1]
  - kind: combined
    text: the Maybelline one that isn't the mascara
    targets: [lipstick-2]
objects:
  - id: lipstick-1
    category: lipstick
    brand: mac
    color: red
    position: [-0.40, 0.20, 0.02]
  - id: lipstick-2
    category: lipstick
    brand: maybelline
    color: nude
    position: [-0.35, 0.22, 0.02]
  - id: mascara-1
    category: mascara
    brand: maybelline
    position: [-0.28, 0.20, 0.02]
  - id: compact-1
    category: powder compact
    position: [-0.15, 0.15, 0.01]
  - id: brush-1
    category: makeup brush
    position: [-0.05, 0.10, 0.01]
  - id: mirror-1
    category: hand mirror
    position: [0.05, 0.25, 0.01]
  - id: bottle-1
    category: perfume
    brand: chanel
    position: [0.20, 0.50, 0.06]
  - id: bottle-2
    category: bottle
    contents: nail polish remover
    kind: acetone
    position: [0.30, 0.45, 0.07]
  - id: bottle-3
    category: nail polish
    brand: opi
    color: pink
    position: [0.38, 0.35, 0.03]
  - id: bag-1
    category: bag
    contents: cotton pads
    position: [0.45, 0.20, 0.04]
  - id: hairbrush-1
    category: hairbrush
    position: [-0.45, 0.45, 0.02]
  - id: tie-1
    category: hair tie
    color: black
    position: [-0.25, 0.40, 0.00]
  - id: tin-1
    category: tin
    contents: bobby pins
    position: [-0.10, 0.45, 0.02]
  - id: bottle-4
    category: micellar water
    brand: garnier
    position: [0.05, 0.55, 0.10]
