name: g9b-garage-shelf
batch: "grounding-r9b"
description: >
  A garage workbench. There is a jug of Prestone antifreeze, a quart of Castrol
  motor oil, a tire pressure gauge, and a flashlight. A roll of gray duct tape
  sits beside a coil of bungee cords. An adjustable wrench and a pair of pliers
  lie next to a coffee can full of nails. There is an open can of Coors beer and
  a pair of work gloves with a hole in one finger.
requests:
  - text: the oil, the Castrol
    kind: brand
    targets: [bottle-1]
  - text: it's pitch black under the car
    kind: need
    targets: [flashlight-1]
  - text: something to grip this nut that's not the wrench
    kind: negation
    targets: [pliers-1]
  - text: that can's open, hand it here before it goes flat
    kind: reference
    targets: [can-1]
  - text: I want to check if my tires need air
    kind: use
    targets: [gauge-1]
  - text: anything sticky? I need to patch this hose
    kind: property
    targets: [tape-1]
  - text: tape or a bungee, something to hold the trunk shut
    kind: alternative
    targets: [tape-1, cords-1]
objects:
  - {id: jug-1, category: jug, brand: prestone, contents: antifreeze, position: [-0.40, 0.40, 0.15]}
  - {id: bottle-1, category: bottle, brand: castrol, contents: motor oil, position: [-0.25, 0.40, 0.10]}
  - {id: gauge-1, category: tire pressure gauge, position: [-0.10, 0.10, 0.01]}
  - {id: flashlight-1, category: flashlight, position: [0.00, 0.15, 0.02]}
  - {id: tape-1, category: duct tape, color: gray, position: [0.15, 0.30, 0.03]}
  - {id: cords-1, category: bungee cords, position: [0.25, 0.30, 0.03]}
  - {id: wrench-1, category: wrench, kind: adjustable, position: [-0.20, 0.20, 0.01]}
  - {id: pliers-1, category: pliers, position: [-0.05, 0.25, 0.01]}
  - {id: can-2, category: coffee can, contents: nails, position: [0.35, 0.45, 0.08]}
  - {id: can-1, category: can, brand: coors, contents: beer, state: open, position: [0.40, 0.15, 0.06]}
  - {id: gloves-1, category: work gloves, state: torn, position: [0.45, 0.30, 0.01]}
