name: g6a-vanity-table
batch: "grounding-r6a"
description: >
  A vanity table with a red MAC lipstick, a nude Maybelline lipstick, a tube
  of Maybelline mascara, a makeup brush, a hairbrush, a powder compact, a
  bottle of Chanel perfume, a bottle of nail polish remover, a bottle of pink
  nail polish, a bag of cotton pads, a hand mirror, a pair of tweezers and a
  black hair tie.
requests:
  - text: My Maybelline, please.
    kind: brand
    targets: [lipstick-2, mascara-1]
    why: The nude lipstick and the mascara are both Maybelline.
  - text: Any lipstick except the red, it's too loud for work.
    kind: negation
    targets: [lipstick-2]
  - text: This chipped polish has to come off before tonight.
    kind: need
    targets: [bottle-2, bag-1]
    why: The remover does the work and the cotton pads go with it.
  - text: Could you give me something to put my hair up in?
    kind: use
    targets: [tie-1]
  - text: What on here smells nice?
    kind: property
    targets: [bottle-1]
  - text: Pass me a brush.
    kind: category
    targets: [brush-1, brush-2]
  - text: That little mirror, pass it, I want to check my teeth.
    kind: reference
    targets: [mirror-1]
  - text: The Chanel lipstick.
    kind: combined
    targets: []
    why: The Chanel is perfume; the lipsticks are MAC and Maybelline.
objects:
  - id: lipstick-1
    category: lipstick
    brand: mac
    color: red
    position: [-0.3, 0.2, 0.04]
  - id: lipstick-2
    category: lipstick
    brand: maybelline
    color: nude
    position: [-0.25, 0.22, 0.04]
  - id: mascara-1
    category: mascara
    brand: maybelline
    position: [-0.2, 0.2, 0.05]
  - id: brush-1
    category: makeup brush
    position: [-0.1, 0.15, 0.01]
  - id: brush-2
    category: hairbrush
    position: [0.3, 0.2, 0.02]
  - id: compact-1
    category: compact
    contents: powder
    position: [0.0, 0.25, 0.01]
  - id: bottle-1
    category: bottle
    brand: chanel
    contents: perfume
    position: [0.1, 0.45, 0.06]
  - id: bottle-2
    category: bottle
    contents: nail polish remover
    position: [0.2, 0.45, 0.07]
  - id: bottle-3
    category: nail polish
    color: pink
    position: [0.25, 0.35, 0.03]
  - id: bag-1
    category: bag
    contents: cotton pads
    position: [0.4, 0.45, 0.05]
  - id: mirror-1
    category: hand mirror
    position: [-0.4, 0.4, 0.01]
  - id: tweezers-1
    category: tweezers
    position: [0.05, 0.12, 0.005]
  - id: tie-1
    category: hair tie
    color: black
    position: [0.4, 0.15, 0.005]
