name: g7b-craft-table
batch: "grounding-r7b"
description: >
  A craft table covered in supplies: an orange pair of Fiskars scissors, a small
  purple pair of kids' safety scissors, an Elmer's glue stick and a hot glue gun
  that is plugged in and hot. There's a roll of washi tape, a stack of
  construction paper, a jar of gold glitter, a red Crayola marker, a green
  Crayola marker, a box of Crayola crayons, a paintbrush and a cup of murky
  paint water.
requests:
  - text: "What can I use to stick these sequins down?"
    kind: use
    targets: [glue-1, gun-1]
    why: "The glue stick and the glue gun are adhesives; washi tape would not hold sequins."
  - text: "The Fiskars, please."
    kind: brand
    targets: [scissors-1]
  - text: "Anything sparkly I could add to this card?"
    kind: property
    targets: [jar-1]
  - text: "A marker, just not the red one."
    kind: negation
    targets: [marker-2]
  - text: "Crayons or markers, doesn't matter which."
    kind: alternative
    targets: [box-1, marker-1, marker-2]
  - text: "That murky cup, hand it over and I'll go dump it."
    kind: reference
    targets: [cup-1]
  - text: "I need a pair of scissors."
    kind: category
    targets: [scissors-1, scissors-2]
  - text: "Something green from Crayola."
    kind: combined
    targets: [marker-2]
    why: "The crayon box's colours are not described; only the marker is said to be green."
objects:
  - id: scissors-1
    category: scissors
    brand: fiskars
    color: orange
    position: [-0.50, 0.20, 0.01]
  - id: scissors-2
    category: scissors
    type: safety
    color: purple
    position: [-0.42, 0.15, 0.01]
  - id: glue-1
    category: glue stick
    brand: "elmer's"
    position: [-0.30, 0.22, 0.04]
  - id: gun-1
    category: glue gun
    state: hot
    position: [-0.20, 0.45, 0.06]
  - id: tape-1
    category: washi tape
    position: [-0.10, 0.20, 0.01]
  - id: paper-1
    category: construction paper
    position: [0.05, 0.40, 0.01]
  - id: jar-1
    category: jar
    contents: glitter
    color: gold
    position: [0.15, 0.25, 0.04]
  - id: marker-1
    category: marker
    brand: crayola
    color: red
    position: [0.25, 0.15, 0.01]
  - id: marker-2
    category: marker
    brand: crayola
    color: green
    position: [0.30, 0.16, 0.01]
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [0.38, 0.30, 0.02]
  - id: brush-1
    category: paintbrush
    position: [0.48, 0.20, 0.01]
  - id: cup-1
    category: cup
    contents: paint water
    state: dirty
    position: [0.52, 0.40, 0.05]
