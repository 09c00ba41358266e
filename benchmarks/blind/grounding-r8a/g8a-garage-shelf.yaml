name: g8a-garage-shelf
batch: "grounding-r8a"
description: >
  A garage shelf with a quart bottle of Castrol motor oil, a jug of blue
  windshield washer fluid, a can of black spray paint, a pair of work gloves, a
  flashlight, a pack of Duracell AA batteries, a tire pressure gauge, an
  adjustable wrench, a bungee cord, a half-empty bottle of water, and an oily
  rag.
requests:
  - text: The flashlight's dead again.
    kind: need
    targets: [pack-1]
    why: it needs fresh batteries
  - text: Something to check the tires with? They look low.
    kind: use
    targets: [gauge-1]
  - text: Where'd I put the Castrol? Hand it here.
    kind: brand
    targets: [bottle-1]
  - text: The car fluid that isn't the oil.
    kind: negation
    targets: [jug-1]
  - text: anything drinkable up there?
    kind: property
    targets: [bottle-2]
  - text: Pass me a tool.
    kind: category
    targets: [wrench-1, gauge-1, flashlight-1]
    why: the wrench and the gauge are tools, and most people would count a flashlight too
  - text: That rag, chuck it here.
    kind: reference
    targets: [rag-1]
  - text: spray paint in any colour but black
    kind: combined
    targets: []
    why: the only spray paint is black
objects:
  - {id: bottle-1, category: bottle, brand: castrol, contents: motor oil, position: [-0.50, 0.20, 0.10]}
  - {id: jug-1, category: jug, contents: washer fluid, color: blue, position: [-0.35, 0.25, 0.15]}
  - {id: can-1, category: can, contents: spray paint, color: black, position: [-0.20, 0.20, 0.09]}
  - {id: gloves-1, category: work gloves, position: [-0.08, 0.15, 0.02]}
  - {id: flashlight-1, category: flashlight, position: [0.02, 0.18, 0.03]}
  - {id: pack-1, category: pack, brand: duracell, contents: aa batteries, position: [0.10, 0.22, 0.02]}
  - {id: gauge-1, category: tire pressure gauge, position: [0.20, 0.15, 0.01]}
  - {id: wrench-1, category: wrench, kind: adjustable, position: [0.30, 0.18, 0.01]}
  - {id: bungee-1, category: bungee cord, position: [0.40, 0.20, 0.02]}
  - {id: bottle-2, category: bottle, contents: water, state: half-empty, position: [0.50, 0.22, 0.10]}
  - {id: rag-1, category: rag, state: oily, position: [0.58, 0.15, 0.01]}
