name: g10b-vanity-table
batch: "grounding-r10b"
description: >
  A vanity table with a red Maybelline lipstick and a pink lipstick, a L'Oréal
  mascara, a hairbrush, a comb, a hand mirror, a bottle of makeup remover, a
  jar of cotton pads, a bottle of blue nail polish the user wore yesterday, a
  bottle of nail polish remover, a nail file, a can of Aqua Net hairspray and
  a black scrunchie.
requests:
  - text: "Lipstick, but not the Maybelline."
    kind: negation
    targets: [lipstick-2]
  - text: "My hair's a tangled mess."
    kind: need
    targets: [brush-1, comb-1]
  - text: "Something to tie my hair back with."
    kind: use
    targets: [scrunchie-1]
  - text: "Where's the Aqua Net?"
    kind: brand
    targets: [spray-1]
  - text: "The remover for nails, not the face one."
    kind: combined
    targets: [remover-2]
  - text: "That blue stuff I had on my nails yesterday — pass it over."
    kind: reference
    targets: [polish-1]
  - text: "Anything red?"
    kind: property
    targets: [lipstick-1]
  - text: "Hand me some makeup."
    kind: category
    targets: [lipstick-1, lipstick-2, mascara-1, polish-1]
    why: the lipsticks and mascara; nail polish counts loosely as makeup too.
objects:
  - id: lipstick-1
    category: lipstick
    brand: maybelline
    color: red
    position: [-0.30, 0.10, 0.03]
  - id: lipstick-2
    category: lipstick
    color: pink
    position: [-0.25, 0.12, 0.03]
  - id: mascara-1
    category: mascara
    brand: "l'oréal"
    position: [-0.15, 0.10, 0.04]
  - id: brush-1
    category: hairbrush
    position: [0.30, 0.15, 0.02]
  - id: comb-1
    category: comb
    position: [0.40, 0.10, 0.005]
  - id: mirror-1
    category: hand mirror
    position: [0.00, 0.20, 0.01]
  - id: remover-1
    category: bottle
    contents: makeup remover
    position: [-0.40, 0.40, 0.08]
  - id: pads-1
    category: jar
    contents: cotton pads
    position: [-0.30, 0.45, 0.05]
  - id: polish-1
    category: nail polish
    color: blue
    position: [0.10, 0.35, 0.03]
  - id: remover-2
    category: bottle
    contents: nail polish remover
    position: [0.20, 0.40, 0.08]
  - id: file-1
    category: nail file
    position: [0.15, 0.05, 0.003]
  - id: spray-1
    category: can
    brand: aqua net
    contents: hairspray
    position: [0.45, 0.45, 0.12]
  - id: scrunchie-1
    category: scrunchie
    color: black
    position: [0.05, 0.05, 0.01]
