name: g12b-vanity-table
batch: "grounding-r12b"
description: >
  A bedroom vanity table. There's a tube of Maybelline mascara, a red lipstick, a
  nude lipstick, a powder compact, a bottle of Chanel No. 5 perfume, a hair
  dryer with its plug dangling off the edge, a round brush, a little jar of
  bobby pins, a bottle of micellar water, a bag of cotton pads, a pair of
  tweezers and a scrunchie.
requests:
  - text: I need to take my makeup off before bed
    kind: use
    targets: [bottle-2, bag-1]
    why: micellar water with cotton pads removes makeup; either one helps
  - text: a lipstick that isn't red
    kind: negation
    targets: [lipstick-2]
  - text: could you hand me the Chanel?
    kind: brand
    targets: [bottle-1]
  - text: my eyebrows are a total mess
    kind: need
    targets: [tweezers-1]
  - text: pass me some makeup
    kind: category
    targets: [mascara-1, lipstick-1, lipstick-2, compact-1]
  - text: bobby pins or a scrunchie, I just want my hair out of my face
    kind: alternative
    targets: [jar-1, scrunchie-1]
  - text: something for my eyes - not the tweezers
    kind: combined
    targets: [mascara-1]
objects:
  - {id: mascara-1, category: mascara, brand: maybelline, position: [-0.50, 0.20, 0.01]}
  - {id: lipstick-1, category: lipstick, color: red, position: [-0.40, 0.18, 0.01]}
  - {id: lipstick-2, category: lipstick, color: nude, position: [-0.34, 0.18, 0.01]}
  - {id: compact-1, category: compact, contents: powder, position: [-0.22, 0.22, 0.01]}
  - {id: bottle-1, category: perfume, brand: chanel, position: [-0.10, 0.40, 0.06]}
  - {id: dryer-1, category: hair dryer, position: [0.30, 0.40, 0.06]}
  - {id: brush-1, category: hairbrush, type: round, position: [0.18, 0.30, 0.02]}
  - {id: jar-1, category: jar, contents: bobby pins, size: small, position: [0.05, 0.38, 0.03]}
  - {id: bottle-2, category: bottle, contents: micellar water, position: [0.45, 0.35, 0.09]}
  - {id: bag-1, category: bag, contents: cotton pads, position: [0.52, 0.20, 0.04]}
  - {id: tweezers-1, category: tweezers, position: [-0.05, 0.12, 0.01]}
  - {id: scrunchie-1, category: scrunchie, position: [0.10, 0.12, 0.01]}
