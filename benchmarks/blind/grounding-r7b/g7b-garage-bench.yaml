name: g7b-garage-bench
batch: "grounding-r7b"
description: >
  A garage workbench. There is a bottle of Castrol motor oil, a blue jug of
  windshield washer fluid, a Maglite flashlight, a roll of silver duct tape and
  a roll of black electrical tape. Also on the bench are a tire pressure gauge, a
  set of jumper cables, an empty bucket, a pair of pliers, a can of black
  Rust-Oleum spray paint and a can of CRC brake cleaner.
requests:
  - text: "Car won't start. Battery's completely dead."
    kind: need
    targets: [cables-1]
  - text: "Grab me the Maglite."
    kind: brand
    targets: [flashlight-1]
  - text: "Something to patch this split hose for now."
    kind: use
    targets: [tape-1, tape-2]
    why: "Either roll of tape would do as a temporary patch, duct tape being the obvious one."
  - text: "Pass me whatever's blue on there."
    kind: property
    targets: [jug-1]
  - text: "I need some tape."
    kind: category
    targets: [tape-1, tape-2]
  - text: "Tape, but not the duct tape."
    kind: negation
    targets: [tape-2]
  - text: "A spray can that isn't paint."
    kind: combined
    targets: [can-2]
  - text: "The rubber mallet I left on here yesterday, hand it over."
    kind: reference
    targets: []
    why: "There is no mallet on the bench."
objects:
  - id: bottle-1
    category: bottle
    brand: castrol
    contents: motor oil
    position: [-0.50, 0.40, 0.12]
  - id: jug-1
    category: jug
    contents: windshield washer fluid
    color: blue
    position: [-0.35, 0.45, 0.15]
  - id: flashlight-1
    category: flashlight
    brand: maglite
    position: [-0.25, 0.20, 0.03]
  - id: tape-1
    category: duct tape
    color: silver
    position: [-0.10, 0.20, 0.03]
  - id: tape-2
    category: electrical tape
    color: black
    position: [-0.02, 0.22, 0.01]
  - id: gauge-1
    category: tire pressure gauge
    position: [0.08, 0.15, 0.01]
  - id: cables-1
    category: jumper cables
    position: [0.20, 0.35, 0.03]
  - id: bucket-1
    category: bucket
    state: empty
    position: [0.45, 0.45, 0.15]
  - id: pliers-1
    category: pliers
    position: [0.25, 0.15, 0.01]
  - id: can-1
    category: can
    brand: rust-oleum
    contents: spray paint
    paint_color: black
    position: [0.35, 0.25, 0.09]
  - id: can-2
    category: can
    brand: crc
    contents: brake cleaner
    position: [0.42, 0.22, 0.10]
