name: g11b-dressing-table
batch: "grounding-r11b"
description: >
  A dressing table with a red Maybelline lipstick and a pink lipstick, a
  L'Oreal mascara, a hairbrush, a black comb, a hand mirror, a bottle of blue
  nail polish, a bottle of nail polish remover, a bag of cotton pads, a bottle
  of Chanel perfume, a couple of hair ties, and a can of Aqua Net hairspray.
requests:
  - text: "Pass me a lipstick, would you?"
    kind: category
    targets: [lipstick-1, lipstick-2]
  - text: "The pink lipstick, not the Maybelline."
    kind: combined
    targets: [lipstick-2]
  - text: "My hair is one big knot this morning."
    kind: need
    targets: [brush-1, comb-1]
  - text: "I need to take off this chipped polish."
    kind: use
    targets: [bottle-2]
    why: "The remover does the job; cotton pads alone would not."
  - text: "Anything that smells nice?"
    kind: property
    targets: [bottle-3]
    why: "The perfume; nothing else is described as scented."
  - text: "I want to see how it looks, hand me that mirror."
    kind: reference
    targets: [mirror-1]
  - text: "Pass the Aqua Net, I'm almost done."
    kind: brand
    targets: [can-1]
  - text: "A hair tie or some hairspray, I need this to stay put."
    kind: alternative
    targets: [ties-1, can-1]
objects:
  - id: lipstick-1
    category: lipstick
    brand: "maybelline"
    color: red
    position: [-0.40, 0.15, 0.02]
  - id: lipstick-2
    category: lipstick
    color: pink
    position: [-0.35, 0.15, 0.02]
  - id: mascara-1
    category: mascara
    brand: "l'oreal"
    position: [-0.28, 0.18, 0.02]
  - id: brush-1
    category: hairbrush
    position: [0.30, 0.20, 0.02]
  - id: comb-1
    category: comb
    color: black
    position: [0.38, 0.15, 0.01]
  - id: mirror-1
    category: hand mirror
    position: [0.00, 0.20, 0.01]
  - id: bottle-1
    category: bottle
    contents: nail polish
    color: blue
    position: [-0.15, 0.35, 0.03]
  - id: bottle-2
    category: bottle
    contents: nail polish remover
    position: [-0.05, 0.40, 0.07]
  - id: bag-1
    category: bag
    contents: cotton pads
    position: [0.10, 0.40, 0.04]
  - id: bottle-3
    category: bottle
    brand: "chanel"
    contents: perfume
    position: [0.20, 0.45, 0.06]
  - id: ties-1
    category: hair tie
    position: [0.45, 0.30, 0.01]
  - id: can-1
    category: can
    brand: "aqua net"
    contents: hairspray
    position: [0.35, 0.45, 0.11]
