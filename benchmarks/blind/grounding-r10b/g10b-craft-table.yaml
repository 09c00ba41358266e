name: g10b-craft-table
batch: "grounding-r10b"
description: >
  A craft table with a pair of orange Fiskars scissors and a small pair of
  green child-safety scissors, an Elmer's glue stick, a hot glue gun that is
  plugged in, a stack of coloured paper, a box of Crayola crayons, a red
  marker and a blue marker, a roll of striped washi tape, a metal ruler, a jar
  of gold glitter, a cup of dirty paint water with a paintbrush standing in
  it, and an X-Acto knife.
requests:
  - text: "I need to cut out this shape."
    kind: use
    targets: [scissors-1, scissors-2, knife-1]
  - text: "Where'd the X-Acto go? Can you pass it?"
    kind: brand
    targets: [knife-1]
  - text: "Scissors for my five-year-old — not the sharp grown-up pair."
    kind: combined
    targets: [scissors-2]
  - text: "Anything sticky?"
    kind: property
    targets: [glue-1, gun-1, tape-1]
    why: the glue stick, the glue gun and the washi tape all stick.
  - text: "Can I have a felt-tip?"
    kind: category
    targets: [marker-1, marker-2]
    why: a felt-tip is a marker.
  - text: "The brush is soaking in that murky water — fish it out for me."
    kind: reference
    targets: [brush-1]
  - text: "Glitter or washi tape, whichever you can reach."
    kind: alternative
    targets: [jar-1, tape-1]
  - text: "Something to stick this down with, but not the glue gun."
    kind: negation
    targets: [glue-1, tape-1]
objects:
  - id: scissors-1
    category: scissors
    brand: fiskars
    color: orange
    position: [-0.45, 0.15, 0.01]
  - id: scissors-2
    category: scissors
    kind: child-safety
    color: green
    position: [-0.38, 0.10, 0.01]
  - id: glue-1
    category: glue stick
    brand: "elmer's"
    position: [-0.20, 0.25, 0.04]
  - id: gun-1
    category: glue gun
    state: hot
    position: [0.45, 0.50, 0.06]
  - id: paper-1
    category: paper
    color: mixed
    position: [0.00, 0.45, 0.01]
  - id: crayons-1
    category: box
    contents: crayons
    brand: crayola
    position: [0.20, 0.30, 0.02]
  - id: marker-1
    category: marker
    color: red
    position: [0.10, 0.10, 0.01]
  - id: marker-2
    category: marker
    color: blue
    position: [0.14, 0.12, 0.01]
  - id: tape-1
    category: tape
    kind: washi
    pattern: striped
    position: [-0.10, 0.40, 0.02]
  - id: ruler-1
    category: ruler
    material: metal
    position: [0.00, 0.05, 0.003]
  - id: jar-1
    category: jar
    contents: glitter
    color: gold
    position: [0.30, 0.45, 0.05]
  - id: cup-1
    category: cup
    contents: paint water
    state: dirty
    position: [0.35, 0.20, 0.05]
  - id: brush-1
    category: paintbrush
    position: [0.35, 0.20, 0.10]
    in: cup-1
  - id: knife-1
    category: craft knife
    brand: "x-acto"
    position: [-0.25, 0.05, 0.005]
