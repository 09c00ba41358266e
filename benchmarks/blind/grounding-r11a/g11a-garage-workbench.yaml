name: g11a-garage-workbench
batch: "grounding-r11a"
description: >
  A garage workbench with a red gas can, a quart bottle of Castrol motor oil,
  a jug of blue windshield washer fluid, a tire pressure gauge, a bike pump,
  a pair of work gloves, a flashlight, a pack of Duracell AA batteries, a roll
  of duct tape, a bucket with a sponge in it, and a bottle of car wax.
requests:
  - text: "I'm about to get my hands filthy."
    kind: need
    targets: [gloves-1]
  - text: "Something I can patch this split hose with, just until Monday."
    kind: use
    targets: [tape-1]
  - text: "Where'd I put the Duracells?"
    kind: brand
    targets: [batteries-1]
  - text: "Is there anything on here that runs on batteries?"
    kind: property
    targets: [flashlight-1]
    why: The flashlight takes batteries; the battery pack itself is not something that runs on them.
  - text: "Some liquid for the car, but not the oil."
    kind: negation
    targets: [gas-can-1, jug-1, bottle-2]
    why: Gasoline, washer fluid and car wax are all liquids used on the car.
  - text: "The thing the sponge is sitting in, fill it up with water for me."
    kind: reference
    targets: [bucket-1]
  - text: "Pass the gauge or the pump, I want to check the tires."
    kind: alternative
    targets: [gauge-1, pump-1]
  - text: "Have we got jumper cables out here?"
    kind: category
    targets: []
    why: There are no jumper cables on the bench.
objects:
  - id: gas-can-1
    category: gas can
    color: "red"
    contents: "gasoline"
    position: [-0.50, 0.55, 0.15]
  - id: bottle-1
    category: bottle
    brand: "castrol"
    contents: "motor oil"
    position: [-0.35, 0.50, 0.10]
  - id: jug-1
    category: jug
    contents: "windshield washer fluid"
    color: "blue"
    position: [-0.20, 0.55, 0.14]
  - id: gauge-1
    category: tire pressure gauge
    position: [-0.10, 0.20, 0.01]
  - id: pump-1
    category: bike pump
    position: [0.00, 0.40, 0.03]
  - id: gloves-1
    category: work gloves
    position: [0.12, 0.20, 0.01]
  - id: flashlight-1
    category: flashlight
    position: [0.22, 0.25, 0.02]
  - id: batteries-1
    category: battery pack
    brand: "duracell"
    kind: "aa"
    position: [0.30, 0.18, 0.01]
  - id: tape-1
    category: duct tape
    position: [0.38, 0.30, 0.03]
  - id: bucket-1
    category: bucket
    position: [0.50, 0.50, 0.15]
  - id: sponge-1
    category: sponge
    in: bucket-1
    position: [0.50, 0.50, 0.05]
  - id: bottle-2
    category: bottle
    contents: "car wax"
    position: [0.40, 0.60, 0.09]
