name: g6b-craft-table
batch: "grounding-r6b"
description: >
  The craft table has a pair of orange-handled Fiskars scissors, an Elmer's
  glue stick, a hot glue gun, a jar of silver glitter, a stack of construction
  paper, a box of Crayola crayons, a red Crayola marker, a blue Crayola marker,
  a roll of washi tape, a plastic ruler, an X-Acto knife, and a cup of murky
  water with two paintbrushes standing in it.
requests:
  - text: "What can I cut this cardstock with?"
    kind: use
    targets: [scissors-1, knife-1]
  - text: "Pass me the X-Acto."
    kind: brand
    targets: [knife-1]
  - text: "A marker, any colour but red."
    kind: negation
    targets: [marker-2]
  - text: "I want something sparkly for the front of the card."
    kind: property
    targets: [jar-1]
  - text: "Washi tape or a glue stick, just to stick this corner down."
    kind: alternative
    targets: [tape-1, gluestick-1]
  - text: "The blue Crayola one."
    kind: combined
    targets: [marker-2]
    why: The crayon box is Crayola too, but only the marker is described as blue.
  - text: "Hand me the cup I've been rinsing my brushes in."
    kind: reference
    targets: [cup-1]
  - text: "My lines keep coming out all wobbly."
    kind: need
    targets: [ruler-1]
objects:
  - id: scissors-1
    category: scissors
    brand: fiskars
    handle_color: orange
    position: [-0.45, 0.20, 0.01]
  - id: gluestick-1
    category: glue stick
    brand: "elmer's"
    position: [-0.35, 0.30, 0.03]
  - id: gun-1
    category: glue gun
    kind: hot
    position: [-0.25, 0.50, 0.06]
  - id: jar-1
    category: jar
    contents: glitter
    color: silver
    position: [-0.15, 0.35, 0.04]
  - id: paper-1
    category: construction paper
    quantity: stack
    position: [0.00, 0.45, 0.01]
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [0.10, 0.25, 0.02]
  - id: marker-1
    category: marker
    brand: crayola
    color: red
    position: [0.18, 0.15, 0.01]
  - id: marker-2
    category: marker
    brand: crayola
    color: blue
    position: [0.22, 0.16, 0.01]
  - id: tape-1
    category: tape roll
    kind: washi
    position: [0.30, 0.35, 0.02]
  - id: ruler-1
    category: ruler
    material: plastic
    position: [0.05, 0.08, 0.00]
  - id: knife-1
    category: craft knife
    brand: x-acto
    position: [0.38, 0.10, 0.01]
  - id: cup-1
    category: cup
    contents: water
    state: murky
    position: [0.48, 0.40, 0.05]
  - id: brush-1
    category: paintbrush
    in: cup-1
    position: [0.47, 0.40, 0.10]
  - id: brush-2
    category: paintbrush
    in: cup-1
    position: [0.49, 0.41, 0.10]
