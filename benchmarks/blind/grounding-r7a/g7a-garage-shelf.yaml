name: g7a-garage-shelf
batch: "grounding-r7a"
description: >
  A workbench in the garage. There is a jug of Castrol motor oil, a green jug
  of Prestone antifreeze, a red can and a black can of Rust-Oleum spray paint,
  a Maglite flashlight, a roll of Gorilla duct tape, an adjustable wrench, a
  tire pressure gauge, a funnel, a shop rag and a blue jug of windshield washer
  fluid.
requests:
  - kind: brand
    text: grab me the Gorilla tape
    targets: [tape-1]
  - kind: negation
    text: spray paint, not the red though
    targets: [can-2]
  - kind: need
    text: it's pitch black under this car
    targets: [flashlight-1]
  - kind: use
    text: I want to check if the tires are low
    targets: [gauge-1]
  - kind: property
    text: anything that comes in a spray can?
    targets: [can-1, can-2]
  - kind: alternative
    text: pliers or vise grips, whatever's there
    targets: []
    why: There are no pliers or locking pliers, only an adjustable wrench.
  - kind: category
    text: bring me one of the car fluids
    targets: [jug-1, jug-2, jug-3]
  - kind: reference
    text: I'll pour it through that funnel, can I have it
    targets: [funnel-1]
objects:
  - id: jug-1
    category: jug
    brand: castrol
    contents: motor oil
    position: [-0.50, 0.50, 0.15]
  - id: jug-2
    category: jug
    brand: prestone
    contents: antifreeze
    color: green
    position: [-0.35, 0.50, 0.15]
  - id: can-1
    category: spray paint
    brand: rust-oleum
    color: red
    position: [-0.15, 0.45, 0.10]
  - id: can-2
    category: spray paint
    brand: rust-oleum
    color: black
    position: [-0.08, 0.45, 0.10]
  - id: flashlight-1
    category: flashlight
    brand: maglite
    position: [0.05, 0.20, 0.02]
  - id: tape-1
    category: duct tape
    brand: gorilla
    position: [0.20, 0.30, 0.03]
  - id: wrench-1
    category: wrench
    kind: adjustable
    position: [0.30, 0.15, 0.01]
  - id: gauge-1
    category: tire pressure gauge
    position: [0.40, 0.25, 0.01]
  - id: funnel-1
    category: funnel
    position: [0.50, 0.45, 0.07]
  - id: rag-1
    category: rag
    position: [-0.20, 0.15, 0.01]
  - id: jug-3
    category: jug
    contents: windshield washer fluid
    color: blue
    position: [0.10, 0.55, 0.15]
