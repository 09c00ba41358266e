name: g11b-garage-shelf
batch: "grounding-r11b"
description: >
  A garage shelf holding a jug of Castrol motor oil, a jug of blue windshield
  washer fluid, a Maglite flashlight, a box of Duracell AA batteries, an
  adjustable wrench, a roll of silver duct tape, a tire pressure gauge, a
  greasy rag, a red can of spray paint, a bucket with a big sponge in it, and a
  half-finished bottle of orange Gatorade.
requests:
  - text: "The power just went out and it's pitch black in here."
    kind: need
    targets: [flashlight-1]
  - text: "Hand me the Castrol, I'm topping up the engine."
    kind: brand
    targets: [jug-1]
  - text: "I want to see if my tires are low, what do I use?"
    kind: use
    targets: [gauge-1]
  - text: "Is any of this actually safe to drink?"
    kind: property
    targets: [bottle-1]
  - text: "That rag is disgusting, give it here and I'll toss it."
    kind: reference
    targets: [rag-1]
  - text: "The blue stuff for the car."
    kind: combined
    targets: [jug-2]
  - text: "Any tape besides the duct tape?"
    kind: negation
    targets: []
    why: "The duct tape is the only tape on the shelf."
  - text: "Wrench or duct tape, I'll make one of them work."
    kind: alternative
    targets: [wrench-1, tape-1]
objects:
  - id: jug-1
    category: jug
    brand: "castrol"
    contents: motor oil
    position: [-0.45, 0.20, 0.12]
  - id: jug-2
    category: jug
    contents: windshield washer fluid
    color: blue
    position: [-0.32, 0.20, 0.14]
  - id: flashlight-1
    category: flashlight
    brand: "maglite"
    position: [-0.18, 0.12, 0.02]
  - id: box-1
    category: box
    brand: "duracell"
    contents: AA batteries
    position: [-0.05, 0.15, 0.02]
  - id: wrench-1
    category: wrench
    kind: adjustable
    position: [0.05, 0.10, 0.01]
  - id: tape-1
    category: duct tape
    color: silver
    position: [0.15, 0.15, 0.03]
  - id: gauge-1
    category: tire pressure gauge
    position: [0.22, 0.10, 0.01]
  - id: rag-1
    category: rag
    state: greasy
    position: [0.30, 0.12, 0.01]
  - id: can-1
    category: can
    contents: spray paint
    color: red
    position: [0.38, 0.22, 0.09]
  - id: bucket-1
    category: bucket
    position: [0.10, 0.30, 0.13]
  - id: sponge-1
    category: sponge
    position: [0.10, 0.30, 0.05]
    in: bucket-1
  - id: bottle-1
    category: bottle
    brand: "gatorade"
    contents: sports drink
    flavor: orange
    state: half-full
    position: [0.45, 0.12, 0.10]
