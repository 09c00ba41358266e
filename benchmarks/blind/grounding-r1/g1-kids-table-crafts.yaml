name: g1-kids-table-crafts
batch: grounding-r1
description: >-
  A low kids' table with a box of Crayola crayons, a pair of green safety scissors, an Elmer's
  glue stick, a tub of purple Play-Doh, a stack of white paper, a juice box of apple juice
  and a little Lego fire truck.
requests:
- text: something to colour in the picture with
  targets: [crayons-1]
  kind: use
- text: something to stick this picture onto the paper
  targets: [gluestick-1]
  kind: use
- text: the Play-Doh
  targets: [playdoh-1]
  kind: brand
- text: I'm thirsty
  targets: [juicebox-1]
  kind: need
- text: a felt-tip marker
  targets: []
  kind: category
  why: crayons are not markers
objects:
- id: crayons-1
  category: box
  position: [-0.489, 0.192, 0.07]
  brand: crayola
  contents: crayons
- id: scissors-1
  category: scissors
  position: [-0.332, 0.186, 0.04]
  kind: safety
  color: green
- id: gluestick-1
  category: glue stick
  position: [-0.147, 0.178, 0.04]
  brand: elmer's
- id: playdoh-1
  category: tub
  position: [0.011, 0.218, 0.04]
  brand: play-doh
  contents: modeling dough
  color: purple
- id: paper-1
  category: paper
  position: [0.145, 0.202, 0.005]
  color: white
  state: stacked
- id: juicebox-1
  category: juice box
  position: [0.337, 0.18, 0.04]
  contents: apple juice
- id: firetruck-1
  category: fire truck
  position: [0.465, 0.201, 0.04]
  brand: lego
  size: small
