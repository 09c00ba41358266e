name: g14b-craft-table
batch: "grounding-r14b"
description: >
  A craft table with a glue stick, a bottle of Elmer's glue, a pair of
  orange-handled scissors, a pack of construction paper, a box of Crayola
  crayons, a red marker, a green marker, a jar of glitter, a roll of Scotch
  tape, a paintbrush, and a cup of dirty paint water.
requests:
  - text: "What can I use to stick this picture onto the card?"
    kind: use
    targets: [glue-stick-1, bottle-1, tape-1]
  - text: "Could you grab the Crayolas?"
    kind: brand
    targets: [box-1]
  - text: "A marker that isn't red."
    kind: negation
    targets: [marker-2]
  - text: "That water's filthy. Take it and dump it, please."
    kind: reference
    targets: [cup-1]
  - text: "I need something sparkly for the unicorn's horn."
    kind: property
    targets: [jar-1]
  - text: "Glue that won't drip everywhere."
    kind: combined
    targets: [glue-stick-1]
    why: "The glue stick is solid; Elmer's is liquid glue."
  - text: "Hand me some paper."
    kind: category
    targets: [pack-1]
  - text: "Crayons or markers, either works."
    kind: alternative
    targets: [box-1, marker-1, marker-2]
objects:
  - id: glue-stick-1
    category: glue stick
    position: [-0.45, 0.20, 0.02]
  - id: bottle-1
    category: bottle
    brand: elmer's
    contents: glue
    position: [-0.35, 0.35, 0.08]
  - id: scissors-1
    category: scissors
    color: orange
    position: [-0.20, 0.15, 0.01]
  - id: pack-1
    category: pack
    contents: construction paper
    position: [0.00, 0.45, 0.01]
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [0.15, 0.30, 0.02]
  - id: marker-1
    category: marker
    color: red
    position: [0.25, 0.20, 0.01]
  - id: marker-2
    category: marker
    color: green
    position: [0.30, 0.22, 0.01]
  - id: jar-1
    category: jar
    contents: glitter
    position: [0.40, 0.45, 0.04]
  - id: tape-1
    category: tape
    brand: scotch
    position: [-0.10, 0.30, 0.03]
  - id: paintbrush-1
    category: paintbrush
    position: [0.45, 0.15, 0.01]
  - id: cup-1
    category: cup
    contents: paint water
    state: dirty
    position: [0.50, 0.35, 0.05]
