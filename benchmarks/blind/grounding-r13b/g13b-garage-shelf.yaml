name: g13b-garage-shelf
batch: "grounding-r13b"
description: >
  A garage shelf holds a jug of Prestone antifreeze, a quart bottle of Mobil 1
  motor oil, a tire pressure gauge, a socket wrench, a flashlight, a pack of
  Duracell AA batteries, a bucket holding a car-wash sponge and a microfiber
  towel, a spray bottle of Windex, and a set of jumper cables.
requests:
  - text: "Something to check the tires with."
    kind: use
    targets: [gauge-1]
  - text: "It's pitch black under the hood, I can't see a thing."
    kind: need
    targets: [flashlight-1]
  - text: "Get me a wrench, please."
    kind: category
    targets: [wrench-1]
  - text: "The towel in that bucket, could you grab it?"
    kind: reference
    targets: [towel-1]
  - text: "Some fluid for the engine that isn't oil."
    kind: negation
    targets: [jug-1]
    why: "Antifreeze goes in the engine; Windex is a glass cleaner."
  - text: "Something for washing the car, other than the towel."
    kind: combined
    targets: [sponge-1]
  - text: "Jumper cables or a battery charger."
    kind: alternative
    targets: [cables-1]
objects:
  - id: jug-1
    category: jug
    brand: prestone
    contents: antifreeze
    position: [-0.45, 0.20, 0.15]
  - id: bottle-1
    category: bottle
    brand: "mobil 1"
    contents: motor oil
    position: [-0.30, 0.20, 0.10]
  - id: gauge-1
    category: tire pressure gauge
    position: [-0.15, 0.10, 0.01]
  - id: wrench-1
    category: wrench
    kind: socket wrench
    position: [-0.05, 0.12, 0.02]
  - id: flashlight-1
    category: flashlight
    position: [0.08, 0.15, 0.02]
  - id: pack-1
    category: pack
    brand: duracell
    contents: AA batteries
    position: [0.18, 0.10, 0.01]
  - id: bucket-1
    category: bucket
    position: [0.35, 0.30, 0.15]
  - id: sponge-1
    category: sponge
    position: [0.34, 0.30, 0.10]
    in: bucket-1
  - id: towel-1
    category: towel
    material: microfiber
    position: [0.36, 0.30, 0.12]
    in: bucket-1
  - id: bottle-2
    category: spray bottle
    brand: windex
    contents: glass cleaner
    position: [0.50, 0.20, 0.12]
  - id: cables-1
    category: jumper cables
    position: [0.10, 0.40, 0.04]
