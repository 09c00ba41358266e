name: g13b-craft-table
batch: "grounding-r13b"
description: >
  A craft table has an Elmer's glue stick, a bottle of white Elmer's school
  glue, a pair of kid's scissors with green handles, a pair of fabric
  scissors, a box of Crayola crayons, a jar holding two paintbrushes, a cup of
  dirty paint water, a pad of construction paper, a roll of washi tape, a
  shaker of gold glitter, and a hot glue gun.
requests:
  - text: "Pass the Elmer's."
    kind: brand
    targets: [glue-1, bottle-1]
    why: "Both the glue stick and the glue bottle are Elmer's."
  - text: "I need something to stick these googly eyes on."
    kind: use
    targets: [glue-1, bottle-1, gun-1]
    why: "Any of the glues would do; washi tape would not hold googly eyes."
  - text: "Scissors, but not the little kid ones."
    kind: negation
    targets: [scissors-2]
  - text: "Anything sparkly?"
    kind: property
    targets: [glitter-1]
  - text: "That water's filthy. Give it here and I'll go dump it."
    kind: reference
    targets: [cup-1]
  - text: "I need a paintbrush."
    kind: category
    targets: [brush-1, brush-2]
  - text: "Glue that doesn't need plugging in and isn't a stick."
    kind: combined
    targets: [bottle-1]
  - text: "Markers or crayons, either works for the coloring."
    kind: alternative
    targets: [box-1]
objects:
  - id: glue-1
    category: glue stick
    brand: "elmer's"
    position: [-0.45, 0.20, 0.02]
  - id: bottle-1
    category: bottle
    brand: "elmer's"
    contents: glue
    color: white
    position: [-0.35, 0.30, 0.08]
  - id: scissors-1
    category: scissors
    kind: "kid's"
    color: green
    position: [-0.20, 0.10, 0.01]
  - id: scissors-2
    category: scissors
    kind: fabric
    position: [-0.05, 0.12, 0.01]
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [0.10, 0.30, 0.02]
  - id: jar-1
    category: jar
    position: [0.25, 0.45, 0.06]
  - id: brush-1
    category: paintbrush
    position: [0.24, 0.45, 0.12]
    in: jar-1
  - id: brush-2
    category: paintbrush
    position: [0.26, 0.45, 0.12]
    in: jar-1
  - id: cup-1
    category: cup
    contents: paint water
    state: dirty
    position: [0.35, 0.30, 0.05]
  - id: pad-1
    category: pad
    contents: construction paper
    position: [0.00, 0.50, 0.01]
  - id: tape-1
    category: tape
    kind: washi tape
    position: [0.45, 0.15, 0.02]
  - id: glitter-1
    category: glitter shaker
    color: gold
    position: [0.50, 0.40, 0.05]
  - id: gun-1
    category: glue gun
    kind: hot glue gun
    position: [-0.25, 0.55, 0.06]
