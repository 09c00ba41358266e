name: g6b-garage-workbench
batch: "grounding-r6b"
description: >
  On the garage workbench: a jug of windshield washer fluid, a quart of Castrol
  motor oil, a pair of work gloves, a pair of safety
  glasses, a set of jumper cables, a funnel, a greasy rag, a Maglite
  flashlight, a roll of duct tape, an adjustable wrench, a pair of pliers, a
  can of black Rust-Oleum spray paint, and a bucket with a sponge in it.
requests:
  - text: "Car's dead again. Battery's completely flat."
    kind: need
    targets: [cables-1]
  - text: "Can you grab the Maglite for me?"
    kind: brand
    targets: [flashlight-1]
  - text: "Something to get the oil in without spilling it everywhere."
    kind: use
    targets: [funnel-1]
  - text: "Anything flammable I should move away from the heater?"
    kind: property
    targets: [bottle-1, can-1, jug-1]
    why: Motor oil and aerosol spray paint burn; washer fluid is usually alcohol-based.
  - text: "Some tape, but not the duct tape."
    kind: negation
    targets: []
    why: Duct tape is the only tape on the bench.
  - text: "The one I wiped the dipstick on, chuck it in the wash."
    kind: reference
    targets: [rag-1]
  - text: "Hand me some protective gear before I start grinding."
    kind: category
    targets: [gloves-1, glasses-1]
  - text: "Something to tighten this nut that isn't the pliers."
    kind: combined
    targets: [wrench-1]
objects:
  - id: jug-1
    category: jug
    contents: windshield washer fluid
    position: [-0.55, 0.45, 0.15]
  - id: bottle-1
    category: bottle
    brand: castrol
    contents: motor oil
    position: [-0.42, 0.40, 0.10]
  - id: gloves-1
    category: work gloves
    position: [-0.20, 0.20, 0.01]
  - id: glasses-1
    category: safety glasses
    position: [-0.12, 0.22, 0.02]
  - id: cables-1
    category: jumper cables
    position: [-0.05, 0.45, 0.04]
  - id: funnel-1
    category: funnel
    position: [0.05, 0.30, 0.07]
  - id: rag-1
    category: rag
    state: greasy
    position: [0.12, 0.10, 0.01]
  - id: flashlight-1
    category: flashlight
    brand: maglite
    position: [0.20, 0.25, 0.02]
  - id: tape-1
    category: tape roll
    kind: duct
    position: [0.28, 0.38, 0.03]
  - id: wrench-1
    category: wrench
    kind: adjustable
    position: [0.32, 0.08, 0.01]
  - id: pliers-1
    category: pliers
    position: [0.38, 0.12, 0.01]
  - id: can-1
    category: spray can
    brand: rust-oleum
    contents: spray paint
    color: black
    position: [0.45, 0.40, 0.10]
  - id: bucket-1
    category: bucket
    position: [0.60, 0.35, 0.14]
  - id: sponge-1
    category: sponge
    in: bucket-1
    position: [0.60, 0.35, 0.04]
