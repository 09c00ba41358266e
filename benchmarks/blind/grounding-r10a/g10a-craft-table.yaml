name: g10a-craft-table
batch: "grounding-r10a"
description: >
  A kids' craft table: a glue stick, a bottle of Elmer's school glue, a pair
  of safety scissors, a pair of pinking shears, a box of Crayola crayons, three
  markers (red, green and purple), a sheet of construction paper, a jar of
  glitter, a roll of Scotch tape, and a paint palette with a brush lying on it.
requests:
  - text: What can I use to stick this feather onto the card?
    kind: use
    targets: [gluestick-1, bottle-1, tape-1]
  - text: Where are the Crayolas?
    kind: brand
    targets: [box-1]
  - text: Any marker except the green one.
    kind: negation
    targets: [marker-1, marker-3]
  - text: Scissors that are safe for a five-year-old, not the zigzag ones.
    kind: combined
    targets: [scissors-1]
  - text: Ooh, something sparkly!
    kind: property
    targets: [jar-1]
  - text: Hand me the scissors.
    kind: category
    targets: [scissors-1, scissors-2]
    why: pinking shears are scissors too
  - text: Pass me the thing the brush is lying on.
    kind: reference
    targets: [palette-1]
  - text: A crayon or a marker, she wants to colour in.
    kind: alternative
    targets: [box-1, marker-1, marker-2, marker-3]
    why: the crayons are in the Crayola box
objects:
  - id: gluestick-1
    category: glue stick
    position: [-0.50, 0.20, 0.02]
  - id: bottle-1
    category: bottle
    brand: "elmer's"
    contents: glue
    position: [-0.42, 0.35, 0.07]
  - id: scissors-1
    category: scissors
    kind: safety
    position: [-0.30, 0.15, 0.01]
  - id: scissors-2
    category: scissors
    kind: pinking shears
    position: [-0.20, 0.18, 0.01]
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [-0.05, 0.40, 0.02]
  - id: marker-1
    category: marker
    color: red
    position: [0.05, 0.20, 0.01]
  - id: marker-2
    category: marker
    color: green
    position: [0.08, 0.21, 0.01]
  - id: marker-3
    category: marker
    color: purple
    position: [0.11, 0.22, 0.01]
  - id: paper-1
    category: paper
    kind: construction
    position: [0.00, 0.30, 0.001]
  - id: jar-1
    category: jar
    contents: glitter
    position: [0.25, 0.50, 0.04]
  - id: tape-1
    category: tape
    brand: scotch
    shape: roll
    position: [0.32, 0.25, 0.02]
  - id: palette-1
    category: paint palette
    position: [0.45, 0.35, 0.01]
  - id: brush-1
    category: paintbrush
    rests_on: palette-1
    position: [0.45, 0.35, 0.02]
