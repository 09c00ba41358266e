name: g13a-vanity-table
batch: "grounding-r13a"
description: >
  A vanity table with a red MAC lipstick, a pink lip gloss, a tube of
  Maybelline mascara, a bottle of foundation, a makeup brush, a hairbrush, a
  little dish of bobby pins, a bottle of Chanel No. 5, a pack of Neutrogena
  makeup remover wipes, a hand mirror, a pair of tweezers and a bottle of red
  nail polish.
requests:
  - text: "Can you pass me the Chanel?"
    kind: brand
    targets: [bottle-2]
  - text: "A brush, please."
    kind: category
    targets: [brush-1, brush-2]
  - text: "The mirror or the tweezers — there's a stray hair in my eyebrow."
    kind: alternative
    targets: [mirror-1, tweezers-1]
  - text: "Something red to put on my lips."
    kind: combined
    targets: [lipstick-1]
  - text: "I really have to get this makeup off before bed."
    kind: need
    targets: [pack-1]
  - text: "A brush that isn't meant for hair."
    kind: negation
    targets: [brush-1]
  - text: "What can I pin my hair up with?"
    kind: use
    targets: [dish-1]
  - text: "Do you see my Fenty highlighter anywhere?"
    kind: brand
    targets: []
    why: "there's no highlighter, Fenty or otherwise"
objects:
  - id: lipstick-1
    category: lipstick
    brand: mac
    color: red
    position: [-0.4, 0.2, 0.02]
  - id: gloss-1
    category: lip gloss
    color: pink
    position: [-0.33, 0.22, 0.02]
  - id: mascara-1
    category: mascara
    brand: maybelline
    position: [-0.25, 0.2, 0.02]
  - id: bottle-1
    category: bottle
    contents: foundation
    position: [-0.15, 0.35, 0.05]
  - id: brush-1
    category: makeup brush
    position: [-0.05, 0.15, 0.01]
  - id: brush-2
    category: hairbrush
    position: [0.3, 0.2, 0.02]
  - id: dish-1
    category: dish
    contents: bobby pins
    position: [0.1, 0.3, 0.01]
  - id: bottle-2
    category: bottle
    brand: chanel
    contents: perfume
    product: "no. 5"
    position: [0.0, 0.5, 0.06]
  - id: pack-1
    category: pack
    brand: neutrogena
    contents: makeup remover wipes
    position: [0.4, 0.4, 0.02]
  - id: mirror-1
    category: hand mirror
    position: [0.45, 0.15, 0.01]
  - id: tweezers-1
    category: tweezers
    position: [0.2, 0.12, 0.01]
  - id: bottle-3
    category: bottle
    contents: nail polish
    color: red
    position: [-0.45, 0.45, 0.03]
