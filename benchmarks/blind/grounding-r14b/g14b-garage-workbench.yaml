name: g14b-garage-workbench
batch: "grounding-r14b"
description: >
  A garage workbench with a red jerry can of gasoline, a bottle of Castrol motor
  oil, a tire pressure gauge, a socket wrench, an adjustable wrench, a
  flashlight, a pair of work gloves, a bucket of soapy water with a sponge in
  it, a jug of windshield washer fluid, and a bag of rags.
requests:
  - text: "It's pitch black under the car, I can't see a thing."
    kind: need
    targets: [flashlight-1]
  - text: "Something to check whether the tires need air."
    kind: use
    targets: [gauge-1]
  - text: "Hand me the Castrol."
    kind: brand
    targets: [bottle-1]
  - text: "A wrench, not the adjustable one."
    kind: negation
    targets: [wrench-1]
  - text: "That sponge in the bucket, fish it out for me."
    kind: reference
    targets: [sponge-1]
  - text: "Which one's highly flammable? Hand it over carefully."
    kind: property
    targets: [jerry-can-1]
    why: "Gasoline is the highly flammable one."
  - text: "Rags or the sponge, whichever's handier."
    kind: alternative
    targets: [bag-1, sponge-1]
  - text: "Some fluid for the car that isn't oil."
    kind: combined
    targets: [jerry-can-1, jug-1]
    why: "Gasoline and windshield washer fluid both go in a car; the soapy water is for washing it."
objects:
  - id: jerry-can-1
    category: jerry can
    color: red
    contents: gasoline
    position: [-0.50, 0.50, 0.18]
  - id: bottle-1
    category: bottle
    brand: castrol
    contents: motor oil
    position: [-0.35, 0.45, 0.12]
  - id: gauge-1
    category: tire pressure gauge
    position: [-0.20, 0.20, 0.01]
  - id: wrench-1
    category: wrench
    kind: socket wrench
    position: [-0.08, 0.18, 0.01]
  - id: wrench-2
    category: wrench
    kind: adjustable
    position: [0.02, 0.18, 0.01]
  - id: flashlight-1
    category: flashlight
    position: [0.12, 0.25, 0.02]
  - id: gloves-1
    category: gloves
    kind: work gloves
    position: [0.22, 0.15, 0.01]
  - id: bucket-1
    category: bucket
    contents: soapy water
    position: [0.35, 0.45, 0.15]
  - id: sponge-1
    category: sponge
    in: bucket-1
    position: [0.35, 0.45, 0.20]
  - id: jug-1
    category: jug
    contents: windshield washer fluid
    position: [0.50, 0.50, 0.15]
  - id: bag-1
    category: bag
    contents: rags
    position: [0.10, 0.50, 0.08]
