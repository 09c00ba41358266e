name: g13a-craft-table
batch: "grounding-r13a"
description: >
  A craft table covered with an orange-handled pair of Fiskars scissors, a UHU
  glue stick, a bottle of Elmer's white glue, a hot glue gun, a box of Crayola
  crayons, a watercolour paint set, a paintbrush, a jar of murky rinse water,
  a stack of coloured paper, a roll of washi tape, a ruler, an X-Acto craft
  knife and a bowl of pom-poms.
requests:
  - text: "I need something that'll get through this cardstock."
    kind: use
    targets: [scissors-1, knife-1]
  - text: "Pass the Elmer's."
    kind: brand
    targets: [bottle-1]
  - text: "Some glue, please."
    kind: category
    targets: [gluestick-1, bottle-1, gun-1]
    why: "the glue gun is loaded with glue too"
  - text: "Glue, but not the hot sort — the kids are helping."
    kind: negation
    targets: [gluestick-1, bottle-1]
  - text: "That water's gone disgusting. Can you take it and swap it for clean?"
    kind: reference
    targets: [jar-1]
  - text: "Is there anything here that heats up?"
    kind: property
    targets: [gun-1]
  - text: "I want this line dead straight."
    kind: need
    targets: [ruler-1]
  - text: "Something with a blade that isn't the scissors."
    kind: combined
    targets: [knife-1]
objects:
  - id: scissors-1
    category: scissors
    brand: fiskars
    color: orange
    position: [-0.5, 0.3, 0.01]
  - id: gluestick-1
    category: glue stick
    brand: uhu
    position: [-0.35, 0.25, 0.02]
  - id: bottle-1
    category: bottle
    brand: elmer's
    contents: white glue
    position: [-0.25, 0.4, 0.07]
  - id: gun-1
    category: glue gun
    kind: hot
    position: [-0.1, 0.55, 0.05]
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [0.05, 0.3, 0.02]
  - id: paint-1
    category: paint set
    kind: watercolour
    position: [0.2, 0.45, 0.01]
  - id: brush-1
    category: paintbrush
    position: [0.28, 0.38, 0.01]
  - id: jar-1
    category: jar
    contents: water
    state: dirty
    position: [0.35, 0.55, 0.06]
  - id: paper-1
    category: paper
    color: assorted
    position: [0.0, 0.7, 0.01]
  - id: tape-1
    category: washi tape
    position: [0.45, 0.25, 0.02]
  - id: ruler-1
    category: ruler
    position: [-0.2, 0.15, 0.01]
  - id: knife-1
    category: craft knife
    brand: x-acto
    position: [0.5, 0.4, 0.01]
  - id: bowl-1
    category: bowl
    contents: pom-poms
    position: [0.55, 0.65, 0.04]
