name: g5a-craft-table
batch: "grounding-r5a"
description: >
  The craft table is covered with a pair of orange-handled scissors, a bottle
  of Elmer's white glue, a Pritt glue stick, a hot glue gun that is heated up,
  a box of Crayola crayons, a metal ruler, a roll of pink washi tape, a jar of
  silver glitter, a stack of coloured paper, a paintbrush, a cup of dirty
  rinse water, and a watercolour palette.
requests:
  - text: "I need something to stick these two bits of card together."
    kind: use
    targets: [bottle-1, gluestick-1, gun-1, tape-1]
    why: Any of the glues would do, and the washi tape can hold card together too.
  - text: "Who's got the Crayolas?"
    kind: brand
    targets: [box-1]
  - text: "Something sparkly for the card, please."
    kind: property
    targets: [jar-1]
  - text: "Glue, but not the hot stuff, the kids are using it."
    kind: negation
    targets: [bottle-1, gluestick-1]
  - text: "That water's filthy, can you pass it over so I can change it?"
    kind: reference
    targets: [cup-1]
  - text: "I need to draw a nice straight line across this page."
    kind: need
    targets: [ruler-1]
  - text: "Either the pink tape or the glue stick."
    kind: alternative
    targets: [tape-1, gluestick-1]
  - text: "Something metal with a straight edge."
    kind: combined
    targets: [ruler-1]
objects:
  - id: scissors-1
    category: scissors
    color: orange
    position: [-0.45, 0.20, 0.01]
  - id: bottle-1
    category: bottle
    brand: elmer's
    contents: glue
    color: white
    position: [-0.30, 0.40, 0.08]
  - id: gluestick-1
    category: glue stick
    brand: pritt
    position: [-0.20, 0.25, 0.02]
  - id: gun-1
    category: glue gun
    state: hot
    position: [0.50, 0.55, 0.06]
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [-0.05, 0.50, 0.03]
  - id: ruler-1
    category: ruler
    material: metal
    position: [0.10, 0.12, 0.005]
  - id: tape-1
    category: washi tape
    color: pink
    position: [0.20, 0.35, 0.02]
  - id: jar-1
    category: jar
    contents: glitter
    color: silver
    position: [0.30, 0.45, 0.04]
  - id: paper-1
    category: paper
    kind: coloured
    state: stacked
    position: [0.00, 0.30, 0.01]
  - id: brush-1
    category: paintbrush
    position: [0.38, 0.20, 0.01]
  - id: cup-1
    category: cup
    contents: water
    state: dirty
    position: [0.45, 0.30, 0.05]
  - id: palette-1
    category: palette
    kind: watercolour
    position: [0.35, 0.60, 0.01]
