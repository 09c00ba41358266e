name: g10a-garage-bench
batch: "grounding-r10a"
description: >
  On the garage workbench: a red gas can, a bottle of Castrol motor oil, a
  tire pressure gauge, an adjustable wrench, a socket set in its case, a roll
  of duct tape, a flashlight, a pair of jumper cables, a bucket with a sponge
  in it, and a bottle of Meguiar's car wash soap.
requests:
  - text: I need something so I can see under the car.
    kind: use
    targets: [flashlight-1]
  - text: Is there anything flammable on here? I'm about to turn the heater on.
    kind: property
    targets: [can-1, bottle-1]
    why: gasoline is flammable and motor oil is combustible
  - text: Bring me the Castrol.
    kind: brand
    targets: [bottle-1]
  - text: A bottle, but not the oil.
    kind: negation
    targets: [bottle-2]
  - text: I need a wrench.
    kind: category
    targets: [wrench-1, case-1]
    why: the socket set is a set of socket wrenches
  - text: The sponge or the bucket, I'm washing the car.
    kind: alternative
    targets: [sponge-1, bucket-1]
  - text: The tires look low. Hand me that gauge thing.
    kind: reference
    targets: [gauge-1]
  - text: Anything here I could touch up this paint scratch with?
    kind: use
    targets: []
    why: there is no paint, touch-up pen or polish on the bench
objects:
  - id: can-1
    category: gas can
    color: red
    contents: gasoline
    position: [-0.50, 0.50, 0.15]
  - id: bottle-1
    category: bottle
    brand: castrol
    contents: motor oil
    position: [-0.35, 0.45, 0.12]
  - id: gauge-1
    category: tire pressure gauge
    position: [-0.20, 0.15, 0.01]
  - id: wrench-1
    category: wrench
    kind: adjustable
    position: [-0.10, 0.20, 0.01]
  - id: case-1
    category: socket set
    position: [0.05, 0.40, 0.04]
  - id: tape-1
    category: duct tape
    shape: roll
    position: [0.15, 0.25, 0.03]
  - id: flashlight-1
    category: flashlight
    position: [0.25, 0.15, 0.02]
  - id: cables-1
    category: jumper cables
    position: [0.30, 0.50, 0.03]
  - id: bucket-1
    category: bucket
    position: [0.45, 0.40, 0.14]
  - id: sponge-1
    category: sponge
    in: bucket-1
    position: [0.45, 0.40, 0.05]
  - id: bottle-2
    category: bottle
    brand: "meguiar's"
    contents: car wash soap
    position: [0.55, 0.25, 0.12]
