name: g9b-vanity-table
batch: "grounding-r9b"
description: >
  A makeup vanity. There is a Maybelline mascara, a red lipstick, a nude
  lipstick, a compact of powder, and a makeup brush in a cup. A bottle of Chanel
  perfume stands next to a bottle of nail polish remover and a pot of cotton
  pads. A hairbrush, a curling iron that is still hot, a few bobby pins, and a
  can of Aquanet hairspray are on the right.
requests:
  - text: a lipstick, not the red, something more subtle
    kind: negation
    targets: [lipstick-2]
  - text: my hair's falling in my face, something to pin it back
    kind: use
    targets: [pins-1]
  - text: the Chanel, I'm going out
    kind: brand
    targets: [bottle-1]
  - text: something that smells nice
    kind: property
    targets: [bottle-1]
  - text: that one's still hot, move it before it scorches the table
    kind: reference
    targets: [iron-1]
  - text: I chipped my polish, I need to take it all off
    kind: need
    targets: [bottle-2, pot-1]
  - text: any eyeliner
    kind: category
    targets: []
    why: mascara but no eyeliner
objects:
  - {id: mascara-1, category: mascara, brand: maybelline, position: [-0.35, 0.20, 0.02]}
  - {id: lipstick-1, category: lipstick, color: red, position: [-0.28, 0.15, 0.02]}
  - {id: lipstick-2, category: lipstick, color: nude, position: [-0.22, 0.15, 0.02]}
  - {id: compact-1, category: compact, contents: powder, position: [-0.12, 0.15, 0.01]}
  - {id: cup-1, category: cup, position: [-0.05, 0.30, 0.05]}
  - {id: brush-1, category: makeup brush, in: cup-1, position: [-0.05, 0.30, 0.09]}
  - {id: bottle-1, category: perfume, brand: chanel, position: [0.05, 0.35, 0.07]}
  - {id: bottle-2, category: bottle, contents: nail polish remover, position: [0.12, 0.35, 0.07]}
  - {id: pot-1, category: pot, contents: cotton pads, position: [0.18, 0.30, 0.04]}
  - {id: hairbrush-1, category: hairbrush, position: [0.25, 0.10, 0.02]}
  - {id: iron-1, category: curling iron, state: hot, position: [0.35, 0.15, 0.03]}
  - {id: pins-1, category: bobby pins, position: [0.42, 0.10, 0.00]}
  - {id: can-1, category: hairspray, brand: aquanet, position: [0.48, 0.30, 0.10]}
