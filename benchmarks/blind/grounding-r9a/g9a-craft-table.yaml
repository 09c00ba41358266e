name: g9a-craft-table
batch: "grounding-r9a"
description: >
  A craft table with a pair of orange-handled Fiskars scissors, a pair of
  pinking shears, a glue stick, a bottle of Elmer's white glue, a hot glue gun,
  a jar of red glitter, a pot of blue paint, a paintbrush in a jar of murky
  water, a ball of green yarn, a stack of coloured card, and a ruler.
requests:
  - text: something sticky
    kind: property
    targets: [gluestick-1, elmers-1, gluegun-1]
  - text: the Fiskars please
    kind: brand
    targets: [scissors-1]
  - text: I need to draw a straight line across this card
    kind: use
    targets: [ruler-1]
  - text: some glue, but not the hot stuff, the kids are helping
    kind: combined
    targets: [gluestick-1, elmers-1]
  - text: that brush needs a proper rinse, hand it over
    kind: reference
    targets: [brush-1]
  - text: scissors, any kind
    kind: category
    targets: [scissors-1, shears-1]
    why: pinking shears are a kind of scissors
  - text: glitter or paint, doesn't matter which
    kind: alternative
    targets: [glitter-1, paint-1]
  - text: any yarn that isn't green
    kind: negation
    targets: []
    why: the only yarn is green
objects:
  - {id: scissors-1, category: scissors, brand: fiskars, color: orange, position: [-0.50, 0.20, 0.01]}
  - {id: shears-1, category: pinking shears, position: [-0.40, 0.25, 0.01]}
  - {id: gluestick-1, category: glue stick, position: [-0.30, 0.15, 0.03]}
  - {id: elmers-1, category: glue, brand: elmer's, color: white, position: [-0.20, 0.30, 0.07]}
  - {id: gluegun-1, category: glue gun, kind: hot, position: [-0.05, 0.40, 0.06]}
  - {id: glitter-1, category: jar, contents: glitter, color: red, position: [0.05, 0.25, 0.04]}
  - {id: paint-1, category: pot, contents: paint, color: blue, position: [0.15, 0.30, 0.03]}
  - {id: waterjar-1, category: jar, contents: water, state: murky, position: [0.25, 0.35, 0.06]}
  - {id: brush-1, category: paintbrush, in: waterjar-1, position: [0.25, 0.35, 0.10]}
  - {id: yarn-1, category: yarn, color: green, position: [0.35, 0.25, 0.04]}
  - {id: card-1, category: card, state: stacked, position: [0.45, 0.40, 0.01]}
  - {id: ruler-1, category: ruler, position: [0.50, 0.15, 0.01]}
