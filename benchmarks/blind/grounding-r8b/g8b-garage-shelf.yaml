name: g8b-garage-shelf
batch: "grounding-r8b"
description: >
  A garage shelf with a bottle of Castrol motor oil, a blue jug of windshield
  washer fluid, a red can and a black can of Rust-Oleum spray paint, a Maglite
  flashlight, a pack of Duracell AA batteries, a roll of silver duct tape, a
  tire pressure gauge, a dirty rag and a clean rag, a funnel, a set of jumper
  cables, and a bucket with a sponge in it.
requests:
  - text: "Grab the Maglite for me."
    kind: brand
    targets: [flashlight-1]
  - text: "Car's dead, the battery's flat again."
    kind: need
    targets: [cables-1]
  - text: "Have we got any Energizers?"
    kind: brand
    targets: []
    why: The only batteries are Duracell.
  - text: "The spray paint that's not red."
    kind: negation
    targets: [can-2]
  - text: "The tire gauge or the funnel, whichever you reach first."
    kind: alternative
    targets: [gauge-1, funnel-1]
  - text: "A clean rag I can wipe the dipstick with."
    kind: combined
    targets: [rag-2]
  - text: "Something so I can pour the oil in without spilling it everywhere."
    kind: use
    targets: [funnel-1]
  - text: "The thing the sponge is sitting in, I need to fill it."
    kind: reference
    targets: [bucket-1]
objects:
  - id: bottle-1
    category: bottle
    brand: castrol
    contents: motor oil
    position: [-0.50, 0.20, 0.12]
  - id: jug-1
    category: jug
    contents: windshield washer fluid
    color: blue
    position: [-0.38, 0.22, 0.15]
  - id: can-1
    category: can
    brand: rust-oleum
    contents: spray paint
    color: red
    position: [-0.25, 0.20, 0.10]
  - id: can-2
    category: can
    brand: rust-oleum
    contents: spray paint
    color: black
    position: [-0.18, 0.20, 0.10]
  - id: flashlight-1
    category: flashlight
    brand: maglite
    position: [-0.05, 0.10, 0.02]
  - id: batteries-1
    category: package
    brand: duracell
    contents: aa batteries
    position: [0.05, 0.12, 0.01]
  - id: tape-1
    category: duct tape
    color: silver
    position: [0.15, 0.15, 0.03]
  - id: gauge-1
    category: tire pressure gauge
    position: [0.22, 0.08, 0.01]
  - id: rag-1
    category: rag
    state: dirty
    position: [0.30, 0.15, 0.01]
  - id: rag-2
    category: rag
    state: clean
    position: [0.36, 0.18, 0.01]
  - id: funnel-1
    category: funnel
    position: [0.45, 0.20, 0.06]
  - id: cables-1
    category: jumper cables
    position: [0.10, 0.30, 0.04]
  - id: bucket-1
    category: bucket
    position: [0.55, 0.30, 0.15]
  - id: sponge-1
    category: sponge
    position: [0.55, 0.30, 0.05]
    in: bucket-1
