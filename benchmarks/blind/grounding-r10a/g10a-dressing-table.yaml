name: g10a-dressing-table
batch: "grounding-r10a"
description: >
  On the dressing table: a red MAC lipstick, a pink Maybelline lip gloss, a
  mascara, a bottle of Chanel perfume, a hairbrush, a comb, a hair dryer, a
  jar of Nivea cream, a bottle of nail polish remover, a bottle of blue nail
  polish, a bag of cotton pads, and a mirror.
requests:
  - text: I want to take this chipped polish off.
    kind: use
    targets: [bottle-2]
    why: the remover does it; cotton pads alone will not
  - text: My Chanel, please.
    kind: brand
    targets: [bottle-1]
  - text: Could you grab me some makeup?
    kind: category
    targets: [lipstick-1, gloss-1, mascara-1]
    why: lipstick, gloss and mascara are makeup; perfume, cream and nail polish are not usually called that
  - text: Lip colour, but not the red.
    kind: negation
    targets: [gloss-1]
  - text: My hands feel so dry.
    kind: need
    targets: [jar-1]
  - text: The comb or the brush, whichever.
    kind: alternative
    targets: [comb-1, hairbrush-1]
  - text: My hair's still wet. Plug that in and pass it to me.
    kind: reference
    targets: [dryer-1]
    why: the hair dryer is the thing to plug in for wet hair
  - text: Something red for my lips.
    kind: combined
    targets: [lipstick-1]
objects:
  - id: lipstick-1
    category: lipstick
    brand: mac
    color: red
    position: [-0.45, 0.20, 0.03]
  - id: gloss-1
    category: lip gloss
    brand: maybelline
    color: pink
    position: [-0.38, 0.20, 0.03]
  - id: mascara-1
    category: mascara
    position: [-0.30, 0.22, 0.03]
  - id: bottle-1
    category: perfume bottle
    brand: chanel
    contents: perfume
    position: [-0.15, 0.45, 0.06]
  - id: hairbrush-1
    category: hairbrush
    position: [-0.05, 0.20, 0.02]
  - id: comb-1
    category: comb
    position: [0.05, 0.18, 0.01]
  - id: dryer-1
    category: hair dryer
    position: [0.20, 0.45, 0.08]
  - id: jar-1
    category: jar
    brand: nivea
    contents: cream
    position: [0.30, 0.25, 0.03]
  - id: bottle-2
    category: bottle
    contents: nail polish remover
    position: [0.38, 0.40, 0.07]
  - id: bottle-3
    category: nail polish bottle
    color: blue
    position: [0.44, 0.22, 0.03]
  - id: bag-1
    category: bag
    contents: cotton pads
    position: [0.52, 0.35, 0.04]
  - id: mirror-1
    category: mirror
    position: [0.00, 0.65, 0.15]
