name: g12a-craft-table
batch: "grounding-r12a"
description: >
  A craft table: an Elmer's glue stick, a hot glue gun that is switched on and
  hot, a pair of orange-handled Fiskars scissors, a stack of construction
  paper, a red Crayola marker, a green Crayola marker, a jar of silver glitter,
  a spool of pink ribbon, a jar of blue paint, a paintbrush, an X-Acto knife,
  a metal ruler and a jar of dirty rinse water.
requests:
  - text: "I need something to stick these two bits of card together"
    kind: use
    targets: [glue-stick-1, glue-gun-1]
  - text: "is there anything sharp? I want to trim this edge"
    kind: property
    targets: [scissors-1, knife-1]
  - text: "where did the X-Acto go? pass it"
    kind: brand
    targets: [knife-1]
  - text: "a marker, just not the red one"
    kind: negation
    targets: [marker-2]
  - text: "that water is disgusting, hand it to me and I'll go tip it out"
    kind: reference
    targets: [water-1]
  - text: "a cutting tool, but not a blade, the kids are using it"
    kind: combined
    targets: [scissors-1]
    why: The X-Acto is a bare blade; scissors are the other cutting tool.
  - text: "ribbon or glitter for the card, either's fine"
    kind: alternative
    targets: [ribbon-1, glitter-1]
  - text: "anything on here I could eat?"
    kind: property
    targets: []
    why: Nothing on the craft table is food.
objects:
  - id: glue-stick-1
    category: glue stick
    brand: elmer's
    position: [-0.50, 0.20, 0.01]
  - id: glue-gun-1
    category: glue gun
    state: hot
    position: [-0.55, 0.50, 0.06]
  - id: scissors-1
    category: scissors
    brand: fiskars
    color: orange
    position: [-0.30, 0.15, 0.01]
  - id: paper-1
    category: construction paper
    position: [0.00, 0.35, 0.01]
  - id: marker-1
    category: marker
    brand: crayola
    color: red
    position: [-0.15, 0.20, 0.01]
  - id: marker-2
    category: marker
    brand: crayola
    color: green
    position: [-0.12, 0.22, 0.01]
  - id: glitter-1
    category: jar
    contents: glitter
    color: silver
    position: [0.20, 0.55, 0.04]
  - id: ribbon-1
    category: ribbon
    color: pink
    position: [0.30, 0.55, 0.03]
  - id: paint-1
    category: jar
    contents: paint
    color: blue
    position: [0.35, 0.30, 0.04]
  - id: brush-1
    category: paintbrush
    position: [0.42, 0.28, 0.01]
  - id: knife-1
    category: craft knife
    brand: x-acto
    position: [0.15, 0.15, 0.01]
  - id: ruler-1
    category: ruler
    material: metal
    position: [0.00, 0.12, 0.003]
  - id: water-1
    category: jar
    contents: rinse water
    state: dirty
    position: [0.50, 0.35, 0.05]
