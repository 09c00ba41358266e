name: g9a-vanity
batch: "grounding-r9a"
description: >
  A bedroom vanity with a red Maybelline lipstick, a black eyeliner pencil, a
  tube of mascara, a bottle of Chanel perfume, a hairbrush, a pack of bobby
  pins, a round mirror, a bottle of micellar water, a bag of cotton pads, and
  a hair straightener that is still hot.
requests:
  - text: the Maybelline
    kind: brand
    targets: [lipstick-1]
  - text: some makeup, but not the lipstick
    kind: negation
    targets: [eyeliner-1, mascara-1]
  - text: I need to take this makeup off before bed
    kind: need
    targets: [micellar-1, pads-1]
  - text: careful, that's hot, move it away from the edge
    kind: reference
    targets: [straightener-1]
  - text: something to pin my fringe back
    kind: use
    targets: [pins-1]
  - text: a comb or a brush
    kind: alternative
    targets: [brush-1]
    why: there is no comb, the hairbrush fits
  - text: a pink lipstick
    kind: combined
    targets: []
    why: the only lipstick is red
  - text: something that smells nice
    kind: property
    targets: [perfume-1]
objects:
  - {id: lipstick-1, category: lipstick, brand: maybelline, color: red, position: [-0.35, 0.15, 0.02]}
  - {id: eyeliner-1, category: eyeliner, color: black, position: [-0.28, 0.12, 0.01]}
  - {id: mascara-1, category: mascara, position: [-0.22, 0.15, 0.01]}
  - {id: perfume-1, category: perfume, brand: chanel, position: [-0.10, 0.35, 0.07]}
  - {id: brush-1, category: hairbrush, position: [0.00, 0.20, 0.02]}
  - {id: pins-1, category: bobby pins, position: [0.08, 0.15, 0.01]}
  - {id: mirror-1, category: mirror, kind: round, position: [0.00, 0.50, 0.15]}
  - {id: micellar-1, category: bottle, contents: micellar water, position: [0.20, 0.35, 0.09]}
  - {id: pads-1, category: cotton pads, position: [0.28, 0.25, 0.04]}
  - {id: straightener-1, category: hair straightener, state: hot, position: [0.40, 0.10, 0.02]}
