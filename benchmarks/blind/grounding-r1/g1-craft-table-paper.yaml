name: g1-craft-table-paper
batch: grounding-r1
description: >-
  Craft table with a pair of orange-handled Fiskars scissors, a craft knife, a roll of clear
  Scotch tape, a bottle of Elmer's white glue, a hot glue gun, a stack of coloured card, a
  metal ruler and a pencil.
requests:
- text: something to cut paper with
  targets: [fiskars-1, craftknife-1]
  kind: use
- text: something to stick two pieces of card together
  targets: [scotch-1, elmers-1, gluegun-1]
  kind: use
- text: glue, but not the hot glue gun
  targets: [elmers-1]
  kind: negation
- text: something to measure ten centimetres
  targets: [ruler-1]
  kind: use
- text: the Fiskars
  targets: [fiskars-1]
  kind: brand
objects:
- id: fiskars-1
  category: scissors
  position: [-0.468, 0.227, 0.04]
  brand: fiskars
  handle_color: orange
- id: craftknife-1
  category: craft knife
  position: [-0.306, 0.209, 0.04]
- id: scotch-1
  category: tape
  position: [-0.146, 0.171, 0.03]
  brand: scotch
  color: clear
- id: elmers-1
  category: bottle
  position: [0.015, 0.21, 0.12]
  brand: elmer's
  contents: glue
  color: white
- id: gluegun-1
  category: glue gun
  position: [0.17, 0.216, 0.04]
  kind: hot
- id: card-1
  category: card
  position: [0.333, 0.225, 0.04]
  color: assorted
  state: stacked
- id: ruler-1
  category: ruler
  position: [0.49, 0.227, 0.04]
  material: metal
- id: pencil-1
  category: pencil
  position: [-0.498, 0.38, 0.01]
