name: g13a-garage-shelf
batch: "grounding-r13a"
description: >
  A garage shelf with a jug of Castrol motor oil, a jug of blue windshield
  washer fluid, a red can of Rust-Oleum spray paint, a bucket with a sponge in
  it, a tire pressure gauge, a Maglite flashlight, a roll of duct tape, a set
  of jumper cables, a funnel, an ice scraper and a dirty rag.
requests:
  - text: "Hand me the Maglite, I can't see a thing under here."
    kind: brand
    targets: [flashlight-1]
  - text: "The car battery's gone flat on me again."
    kind: need
    targets: [cables-1]
  - text: "I'm topping up the oil and I don't want it all over the engine."
    kind: use
    targets: [funnel-1]
  - text: "Pass me that sponge, would you?"
    kind: reference
    targets: [sponge-1]
  - text: "Not the Castrol — the other jug."
    kind: negation
    targets: [jug-2]
  - text: "Is there something blue on that shelf?"
    kind: property
    targets: [jug-2]
  - text: "Have we got any tape out here?"
    kind: category
    targets: [tape-1]
  - text: "A rag that's actually clean, if there is one."
    kind: combined
    targets: []
    why: "the only rag is dirty"
objects:
  - id: jug-1
    category: jug
    brand: castrol
    contents: motor oil
    position: [-0.5, 0.3, 0.14]
  - id: jug-2
    category: jug
    contents: washer fluid
    color: blue
    position: [-0.35, 0.3, 0.14]
  - id: can-1
    category: can
    brand: rust-oleum
    contents: spray paint
    color: red
    position: [-0.2, 0.25, 0.1]
  - id: bucket-1
    category: bucket
    position: [0.0, 0.35, 0.14]
  - id: sponge-1
    category: sponge
    position: [0.0, 0.35, 0.05]
    in: bucket-1
  - id: gauge-1
    category: tire pressure gauge
    position: [0.15, 0.15, 0.01]
  - id: flashlight-1
    category: flashlight
    brand: maglite
    position: [0.25, 0.2, 0.02]
  - id: tape-1
    category: duct tape
    position: [0.35, 0.3, 0.03]
  - id: cables-1
    category: jumper cables
    position: [0.5, 0.35, 0.04]
  - id: funnel-1
    category: funnel
    position: [-0.1, 0.15, 0.05]
  - id: scraper-1
    category: ice scraper
    position: [0.4, 0.1, 0.01]
  - id: rag-1
    category: rag
    state: dirty
    position: [0.55, 0.15, 0.01]
