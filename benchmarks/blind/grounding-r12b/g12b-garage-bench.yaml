name: g12b-garage-bench
batch: "grounding-r12b"
description: >
  A garage workbench. There's an empty red gas can, a quart bottle of Castrol
  motor oil, a jug of blue windshield washer fluid, a tire pressure gauge, an
  adjustable wrench, a socket set in its case, a pair of work gloves, a rag
  black with grease, a flashlight, a pack of AA Duracell batteries, a car-wash
  sponge and a bungee cord.
requests:
  - text: the dashboard says the engine's low on oil
    kind: need
    targets: [bottle-1]
  - text: I need something to loosen this nut
    kind: use
    targets: [wrench-1, case-1]
    why: the adjustable wrench or a socket from the set
  - text: that rag's gross, hand it here so I can chuck it
    kind: reference
    targets: [rag-1]
  - text: a fluid for the car that isn't the oil
    kind: negation
    targets: [jug-1]
    why: washer fluid; the gas can is empty
  - text: pass me the blue one
    kind: property
    targets: [jug-1]
  - text: grab the Duracells, the flashlight's dying
    kind: brand
    targets: [pack-1]
  - text: something to hold the kayak down on the roof rack - not tape
    kind: combined
    targets: [cord-1]
  - text: the sponge or the rag, either's fine for wiping the dipstick
    kind: alternative
    targets: [sponge-1, rag-1]
objects:
  - {id: can-1, category: gas can, color: red, state: empty, position: [-0.60, 0.45, 0.15]}
  - {id: bottle-1, category: bottle, brand: castrol, contents: motor oil, position: [-0.42, 0.45, 0.11]}
  - {id: jug-1, category: jug, contents: windshield washer fluid, color: blue, position: [-0.25, 0.48, 0.15]}
  - {id: gauge-1, category: tire pressure gauge, position: [-0.40, 0.15, 0.01]}
  - {id: wrench-1, category: wrench, type: adjustable, position: [-0.25, 0.15, 0.01]}
  - {id: case-1, category: socket set, position: [-0.05, 0.35, 0.04]}
  - {id: gloves-1, category: work gloves, position: [0.10, 0.15, 0.01]}
  - {id: rag-1, category: rag, state: greasy, position: [0.22, 0.18, 0.01]}
  - {id: flashlight-1, category: flashlight, position: [0.32, 0.30, 0.02]}
  - {id: pack-1, category: batteries, brand: duracell, type: AA, position: [0.42, 0.30, 0.01]}
  - {id: sponge-1, category: sponge, position: [0.50, 0.15, 0.03]}
  - {id: cord-1, category: bungee cord, position: [0.55, 0.45, 0.01]}
