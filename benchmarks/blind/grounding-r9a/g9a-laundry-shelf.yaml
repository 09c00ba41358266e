name: g9a-laundry-shelf
batch: "grounding-r9a"
description: >
  A laundry room shelf with a jug of Tide detergent, a box of Lenor fabric
  softener sheets, a bottle of bleach, a stain-remover spray, a lint roller,
  a basket of clean folded towels, a single odd sock, a sewing kit, and a
  clothes brush.
requests:
  - text: there's cat hair all over my trousers
    kind: need
    targets: [roller-1, clothesbrush-1]
  - text: the Tide
    kind: brand
    targets: [tide-1]
  - text: I got ketchup on my shirt
    kind: need
    targets: [stain-1]
  - text: whatever's corrosive, put it up high away from the kids
    kind: property
    targets: [bleach-1]
  - text: something I can sew this button back on with
    kind: use
    targets: [kit-1]
  - text: anything that's safe on coloureds, not bleach
    kind: negation
    targets: [tide-1, sheets-1, stain-1]
  - text: where's the other one of these, hand me the pair to this sock
    kind: reference
    targets: []
    why: there is only one odd sock and no pair
objects:
  - {id: tide-1, category: detergent, brand: tide, position: [-0.45, 0.30, 0.15]}
  - {id: sheets-1, category: dryer sheets, brand: lenor, position: [-0.30, 0.30, 0.08]}
  - {id: bleach-1, category: bottle, contents: bleach, position: [-0.15, 0.32, 0.14]}
  - {id: stain-1, category: stain remover, position: [-0.05, 0.25, 0.10]}
  - {id: roller-1, category: lint roller, position: [0.05, 0.15, 0.03]}
  - {id: basket-1, category: basket, contents: towels, position: [0.25, 0.35, 0.12]}
  - {id: towel-1, category: towel, state: clean, in: basket-1, position: [0.23, 0.35, 0.15]}
  - {id: towel-2, category: towel, state: clean, in: basket-1, position: [0.27, 0.35, 0.18]}
  - {id: sock-1, category: sock, position: [0.40, 0.15, 0.01]}
  - {id: kit-1, category: sewing kit, position: [0.50, 0.25, 0.03]}
  - {id: clothesbrush-1, category: clothes brush, position: [0.58, 0.20, 0.02]}
