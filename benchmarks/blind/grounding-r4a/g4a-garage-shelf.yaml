name: g4a-garage-shelf
batch: "grounding-r4a"
description: >
  A garage workbench with a jug of windshield washer fluid, a quart of Castrol
  motor oil, a tire pressure gauge, a can of black Rust-Oleum spray paint, a
  bucket with a sponge in it, a pair of work gloves, a flashlight, an
  adjustable wrench, a set of jumper cables, a funnel and a box of zip ties.
requests:
  - text: the car won't start, I think the battery's flat
    kind: need
    targets: [cables-1]
  - text: something so I can pour the oil in without spilling it everywhere
    kind: use
    targets: [funnel-1]
  - text: grab the Castrol
    kind: brand
    targets: [bottle-1]
  - text: which of those is flammable? I want it away from the heater
    kind: property
    targets: [can-1, bottle-1, jug-1]
    why: aerosol paint, motor oil and washer fluid (which contains alcohol) can all burn
  - text: I dropped the sponge in that bucket, fish it out for me
    kind: reference
    targets: [sponge-1]
  - text: don't give me the oil, I want the other fluid
    kind: negation
    targets: [jug-1]
  - text: got any white spray paint?
    kind: combined
    targets: []
    why: the only spray paint is black
  - text: got a spanner?
    kind: category
    targets: [wrench-1]
    why: spanner is the British word for a wrench
objects:
  - id: jug-1
    category: jug
    contents: windshield washer fluid
    position: [-0.50, 0.40, 0.15]
  - id: bottle-1
    category: bottle
    brand: castrol
    contents: motor oil
    position: [-0.38, 0.40, 0.10]
  - id: gauge-1
    category: tire pressure gauge
    position: [-0.25, 0.12, 0.01]
  - id: can-1
    category: spray can
    brand: rust-oleum
    contents: spray paint
    color: black
    position: [-0.20, 0.35, 0.10]
  - id: bucket-1
    category: bucket
    position: [0.50, 0.30, 0.15]
  - id: sponge-1
    category: sponge
    in: bucket-1
    position: [0.50, 0.30, 0.05]
  - id: gloves-1
    category: work gloves
    position: [0.00, 0.15, 0.01]
  - id: flashlight-1
    category: flashlight
    position: [0.12, 0.12, 0.02]
  - id: wrench-1
    category: wrench
    kind: adjustable
    position: [0.20, 0.18, 0.01]
  - id: cables-1
    category: jumper cables
    position: [0.05, 0.45, 0.04]
  - id: funnel-1
    category: funnel
    position: [-0.05, 0.30, 0.06]
  - id: box-1
    category: box
    contents: zip ties
    position: [0.30, 0.40, 0.03]
