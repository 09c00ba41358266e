name: g12b-craft-table
batch: "grounding-r12b"
description: >
  A kids' craft table. There are a glue stick, a bottle of Elmer's white glue, a
  hot glue gun, a pair of safety scissors with green handles, a pair of pinking
  shears, a box of Crayola crayons, a jar of paintbrushes, three small pots of
  paint in red, blue and yellow, a sheet of glitter paper, a ball of yarn and a
  cup of murky rinse water.
requests:
  - text: what can I use to stick these googly eyes on?
    kind: use
    targets: [gluestick-1, bottle-1, gun-1]
  - text: some glue that won't burn the kids' fingers
    kind: combined
    targets: [gluestick-1, bottle-1]
    why: the hot glue gun can burn; the other two glues are safe
  - text: we need a paint that isn't one of the primary colours
    kind: negation
    targets: []
    why: red, blue and yellow are all primary colours
  - text: either the red or the yellow paint
    kind: alternative
    targets: [pot-1, pot-3]
  - text: pass the Crayolas
    kind: brand
    targets: [box-1]
  - text: that cup's disgusting, give it to me and I'll go dump it
    kind: reference
    targets: [cup-1]
  - text: I need a pair of scissors
    kind: category
    targets: [scissors-1, shears-1]
    why: pinking shears are scissors too
  - text: she wants something sparkly for her card
    kind: property
    targets: [paper-1]
objects:
  - {id: gluestick-1, category: glue stick, position: [-0.50, 0.20, 0.02]}
  - {id: bottle-1, category: bottle, brand: elmer's, contents: glue, color: white, position: [-0.40, 0.25, 0.07]}
  - {id: gun-1, category: glue gun, position: [-0.30, 0.45, 0.05]}
  - {id: scissors-1, category: scissors, type: safety scissors, handle_color: green, position: [-0.18, 0.15, 0.01]}
  - {id: shears-1, category: pinking shears, position: [-0.08, 0.18, 0.01]}
  - {id: box-1, category: box, brand: crayola, contents: crayons, position: [0.05, 0.30, 0.02]}
  - {id: jar-1, category: jar, contents: paintbrushes, position: [0.18, 0.48, 0.08]}
  - {id: pot-1, category: paint pot, contents: paint, color: red, position: [0.22, 0.25, 0.03]}
  - {id: pot-2, category: paint pot, contents: paint, color: blue, position: [0.30, 0.25, 0.03]}
  - {id: pot-3, category: paint pot, contents: paint, color: yellow, position: [0.38, 0.25, 0.03]}
  - {id: paper-1, category: paper, type: glitter paper, position: [0.00, 0.10, 0.00]}
  - {id: yarn-1, category: yarn, position: [0.50, 0.40, 0.04]}
  - {id: cup-1, category: cup, contents: rinse water, state: dirty, position: [0.45, 0.15, 0.05]}
