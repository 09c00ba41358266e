name: g14a-craft-table
batch: "grounding-r14a"
description: >
  A craft table covered in supplies: orange-handled Fiskars scissors, a white
  bottle of Elmer's glue, a glue stick, a hot glue gun and a box of Crayola
  crayons. There are sheets of blue and red construction paper, a ball of green
  yarn, a jar of gold glitter, a paintbrush, a cup of dirty rinse water, a
  watercolor palette and a roll of washi tape.
requests:
  - text: "I need to stick these two bits of paper together."
    kind: use
    targets: [bottle-1, gluestick-1, gun-1, tape-1]
  - text: "Where'd the Crayolas go?"
    kind: brand
    targets: [box-1]
  - text: "Some paper, any colour but red."
    kind: negation
    targets: [paper-1]
  - text: "I want to make it sparkly."
    kind: need
    targets: [jar-1]
  - text: "The cup I've been rinsing my brush in needs emptying, hand it over."
    kind: reference
    targets: [cup-1]
  - text: "Glue that doesn't need heating up"
    kind: combined
    targets: [bottle-1, gluestick-1]
  - text: "Do we have any paint?"
    kind: category
    targets: [palette-1]
  - text: "The yarn or the washi tape, either's fine."
    kind: alternative
    targets: [yarn-1, tape-1]
objects:
  - id: scissors-1
    category: scissors
    brand: fiskars
    color: orange
    position: [-0.45, 0.15, 0.01]
  - id: bottle-1
    category: bottle
    brand: elmer's
    contents: glue
    color: white
    position: [-0.35, 0.35, 0.07]
  - id: gluestick-1
    category: glue stick
    position: [-0.28, 0.20, 0.01]
  - id: gun-1
    category: glue gun
    kind: hot
    position: [-0.20, 0.45, 0.05]
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [-0.10, 0.25, 0.02]
  - id: paper-1
    category: paper
    color: blue
    kind: construction
    position: [0.00, 0.10, 0.00]
  - id: paper-2
    category: paper
    color: red
    kind: construction
    position: [0.12, 0.10, 0.00]
  - id: yarn-1
    category: yarn
    color: green
    position: [0.20, 0.40, 0.04]
  - id: jar-1
    category: jar
    contents: glitter
    color: gold
    position: [0.28, 0.30, 0.04]
  - id: brush-1
    category: paintbrush
    position: [0.30, 0.15, 0.01]
  - id: cup-1
    category: cup
    contents: water
    state: dirty
    position: [0.38, 0.25, 0.05]
  - id: palette-1
    category: palette
    kind: watercolor
    position: [0.42, 0.12, 0.01]
  - id: tape-1
    category: tape
    kind: washi
    position: [0.45, 0.40, 0.02]
