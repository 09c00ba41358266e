name: g7a-craft-table
batch: "grounding-r7a"
description: >
  A craft table. There is a pair of orange-handled Fiskars scissors, a pair of
  pinking shears, an Elmer's glue stick, a jar of gold glitter,
  a plastic cup holding a red, a green and a blue Crayola marker, a stack of
  construction paper, a roll of washi tape, a metal ruler, an X-Acto knife,
  and a jar of murky water with a paintbrush standing in it.
requests:
  - kind: use
    text: I need to cut through this cardboard
    targets: [scissors-1, knife-1]
    why: The Fiskars and the craft knife cut cardboard; pinking shears are for fabric and would leave a zigzag.
  - kind: brand
    text: the X-Acto, please, and mind the blade
    targets: [knife-1]
  - kind: category
    text: can you get me a marker?
    targets: [marker-1, marker-2, marker-3]
  - kind: negation
    text: a marker that isn't red or green
    targets: [marker-3]
  - kind: property
    text: anything sticky I can use to hold this corner down?
    targets: [glue-1, tape-1]
  - kind: reference
    text: that jar with the dirty water, bring it here so I can dump it
    targets: [jar-2]
  - kind: combined
    text: the orange scissors, not the zigzag ones
    targets: [scissors-1]
  - kind: need
    text: I want this card to sparkle
    targets: [jar-1]
objects:
  - id: scissors-1
    category: scissors
    brand: fiskars
    color: orange
    position: [-0.50, 0.20, 0.01]
  - id: scissors-2
    category: pinking shears
    position: [-0.40, 0.25, 0.01]
  - id: glue-1
    category: glue stick
    brand: elmer's
    position: [-0.25, 0.15, 0.02]
  - id: jar-1
    category: jar
    contents: glitter
    color: gold
    position: [0.05, 0.35, 0.04]
  - id: cup-1
    category: cup
    material: plastic
    position: [0.20, 0.55, 0.05]
  - id: marker-1
    category: marker
    brand: crayola
    color: red
    position: [0.19, 0.55, 0.10]
    in: cup-1
  - id: marker-2
    category: marker
    brand: crayola
    color: green
    position: [0.21, 0.55, 0.10]
    in: cup-1
  - id: marker-3
    category: marker
    brand: crayola
    color: blue
    position: [0.20, 0.56, 0.10]
    in: cup-1
  - id: paper-1
    category: construction paper
    position: [0.00, 0.20, 0.01]
  - id: tape-1
    category: washi tape
    position: [0.35, 0.20, 0.02]
  - id: ruler-1
    category: ruler
    material: metal
    position: [0.10, 0.10, 0.00]
  - id: knife-1
    category: craft knife
    brand: x-acto
    position: [0.45, 0.15, 0.01]
  - id: jar-2
    category: jar
    contents: water
    state: dirty
    position: [-0.30, 0.55, 0.05]
  - id: brush-1
    category: paintbrush
    position: [-0.30, 0.55, 0.10]
    in: jar-2
