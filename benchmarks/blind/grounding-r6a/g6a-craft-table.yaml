name: g6a-craft-table
batch: "grounding-r6a"
description: >
  A craft table scattered with a pair of orange Fiskars scissors and a small
  green pair of kids' safety scissors, an Elmer's glue stick, a hot glue gun
  that's plugged in, a stack of construction paper, a box of Crayola markers,
  a tube of red acrylic paint, a paintbrush, a cup of murky rinse water, a
  jar of gold glitter, a metal ruler and a ball of purple yarn.
requests:
  - text: I need to get through this cardboard.
    kind: use
    targets: [scissors-1]
    why: The kids' safety scissors won't cut cardboard; the Fiskars will.
  - text: Where's the Elmer's got to?
    kind: brand
    targets: [gluestick-1]
  - text: I want something sparkly for the card.
    kind: property
    targets: [jar-1]
  - text: Is there any glue around?
    kind: category
    targets: [gluestick-1, gun-1]
    why: The glue gun holds glue as well as the glue stick.
  - text: I need a dead straight line across this poster.
    kind: need
    targets: [ruler-1]
  - text: Scissors, please. Not the kiddie ones.
    kind: negation
    targets: [scissors-1]
  - text: That water's filthy. Give it to me and I'll tip it out.
    kind: reference
    targets: [cup-1]
  - text: Something to colour with that isn't paint.
    kind: combined
    targets: [box-1]
    why: The markers are the only colouring tool besides the paint.
objects:
  - id: scissors-1
    category: scissors
    brand: fiskars
    color: orange
    size: 2
    position: [-0.5, 0.2, 0.01]
  - id: scissors-2
    category: scissors
    kind: safety scissors
    color: green
    size: 1
    position: [-0.42, 0.25, 0.01]
  - id: gluestick-1
    category: glue stick
    brand: elmer's
    position: [-0.3, 0.35, 0.04]
  - id: gun-1
    category: glue gun
    state: hot
    position: [-0.15, 0.5, 0.06]
  - id: paper-1
    category: paper
    kind: construction paper
    position: [0.0, 0.3, 0.01]
  - id: box-1
    category: box
    brand: crayola
    contents: markers
    position: [0.15, 0.45, 0.02]
  - id: tube-1
    category: tube
    contents: acrylic paint
    color: red
    position: [0.25, 0.2, 0.01]
  - id: brush-1
    category: paintbrush
    position: [0.3, 0.25, 0.01]
  - id: cup-1
    category: cup
    contents: water
    state: dirty
    position: [0.4, 0.35, 0.05]
  - id: jar-1
    category: jar
    contents: glitter
    color: gold
    position: [0.5, 0.5, 0.04]
  - id: ruler-1
    category: ruler
    material: metal
    position: [0.1, 0.12, 0.005]
  - id: yarn-1
    category: yarn
    color: purple
    position: [0.55, 0.2, 0.04]
