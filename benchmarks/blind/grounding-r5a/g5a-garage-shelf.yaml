name: g5a-garage-shelf
batch: "grounding-r5a"
description: >
  On the garage workbench: a bottle of Castrol motor oil, a blue jug of
  windshield washer fluid, a tire pressure gauge, a socket wrench, an
  adjustable wrench, a Maglite flashlight, a set of jumper cables, an oily
  rag, an empty bucket, a can of black Rust-Oleum spray paint, and a can of
  red Krylon spray paint.
requests:
  - text: "Hand me the Maglite, it's dark under here."
    kind: brand
    targets: [flashlight-1]
  - text: "Pass me a wrench."
    kind: category
    targets: [wrench-1, wrench-2]
  - text: "Anything blue on that bench?"
    kind: property
    targets: [jug-1]
  - text: "I want to check whether my tires need air."
    kind: use
    targets: [gauge-1]
  - text: "Wrench, not the adjustable one."
    kind: negation
    targets: [wrench-1]
  - text: "The oil or the washer fluid, I need to top something up."
    kind: alternative
    targets: [bottle-1, jug-1]
  - text: "That rag I wiped the dipstick with, chuck it over."
    kind: reference
    targets: [rag-1]
  - text: "Red spray paint, not the Rust-Oleum."
    kind: combined
    targets: [can-2]
objects:
  - id: bottle-1
    category: bottle
    brand: castrol
    contents: motor oil
    position: [-0.50, 0.50, 0.12]
  - id: jug-1
    category: jug
    contents: windshield washer fluid
    color: blue
    position: [-0.35, 0.55, 0.15]
  - id: gauge-1
    category: tire pressure gauge
    position: [-0.20, 0.20, 0.01]
  - id: wrench-1
    category: wrench
    kind: socket wrench
    position: [-0.05, 0.25, 0.015]
  - id: wrench-2
    category: wrench
    kind: adjustable wrench
    position: [0.05, 0.22, 0.015]
  - id: flashlight-1
    category: flashlight
    brand: maglite
    position: [0.15, 0.35, 0.02]
  - id: cables-1
    category: jumper cables
    position: [0.30, 0.50, 0.04]
  - id: rag-1
    category: rag
    state: oily
    position: [0.20, 0.15, 0.01]
  - id: bucket-1
    category: bucket
    state: empty
    position: [0.50, 0.40, 0.15]
  - id: can-1
    category: spray can
    brand: rust-oleum
    contents: spray paint
    color: black
    position: [0.38, 0.20, 0.09]
  - id: can-2
    category: spray can
    brand: krylon
    contents: spray paint
    color: red
    position: [0.45, 0.18, 0.09]
