name: g5a-makeup-vanity
batch: "grounding-r5a"
description: >
  On the makeup vanity: a red MAC lipstick, a pink lip gloss, a tube of
  Maybelline mascara, a cup holding a big powder brush and a small eyeliner
  brush, a compact mirror, a bottle of Garnier micellar water, a bag of cotton
  pads, a bottle of Chanel No. 5 perfume, a hairdryer, a tin of bobby pins, a
  bottle of red OPI nail polish, and a bottle of nail polish remover.
requests:
  - text: "My mascara's smudged everywhere, help."
    kind: need
    targets: [bottle-1, bag-1]
    why: Micellar water on a cotton pad is how you take it off; either one would be accepted.
  - text: "Can I borrow a spritz of the Chanel?"
    kind: brand
    targets: [bottle-2]
  - text: "Is there anything red I could put on for tonight?"
    kind: property
    targets: [lipstick-1, bottle-3]
  - text: "Something for my lips that isn't red."
    kind: negation
    targets: [gloss-1]
  - text: "Lipstick or gloss, honestly whatever you grab first."
    kind: alternative
    targets: [lipstick-1, gloss-1]
  - text: "I need something to get this chipped polish off."
    kind: use
    targets: [bottle-4]
  - text: "That little round thing I check my teeth in."
    kind: reference
    targets: [mirror-1]
  - text: "The smaller of the two brushes."
    kind: combined
    targets: [brush-2]
objects:
  - id: lipstick-1
    category: lipstick
    brand: mac
    color: red
    position: [-0.45, 0.15, 0.01]
  - id: gloss-1
    category: lip gloss
    color: pink
    position: [-0.38, 0.15, 0.01]
  - id: mascara-1
    category: mascara
    brand: maybelline
    position: [-0.30, 0.15, 0.01]
  - id: cup-1
    category: cup
    position: [-0.20, 0.40, 0.05]
  - id: brush-1
    category: makeup brush
    kind: powder brush
    size: 2
    in: cup-1
    position: [-0.21, 0.40, 0.10]
  - id: brush-2
    category: makeup brush
    kind: eyeliner brush
    size: 1
    in: cup-1
    position: [-0.19, 0.40, 0.09]
  - id: mirror-1
    category: compact mirror
    position: [0.00, 0.15, 0.01]
  - id: bottle-1
    category: bottle
    brand: garnier
    contents: micellar water
    position: [0.10, 0.45, 0.10]
  - id: bag-1
    category: bag
    contents: cotton pads
    position: [0.20, 0.40, 0.04]
  - id: bottle-2
    category: bottle
    brand: chanel
    contents: perfume
    kind: no. 5
    position: [0.30, 0.50, 0.07]
  - id: dryer-1
    category: hairdryer
    position: [0.45, 0.60, 0.07]
  - id: tin-1
    category: tin
    contents: bobby pins
    position: [0.35, 0.25, 0.01]
  - id: bottle-3
    category: bottle
    brand: opi
    contents: nail polish
    color: red
    position: [0.10, 0.20, 0.03]
  - id: bottle-4
    category: bottle
    contents: nail polish remover
    position: [0.20, 0.25, 0.06]
