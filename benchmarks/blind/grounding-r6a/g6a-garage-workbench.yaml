name: g6a-garage-workbench
batch: "grounding-r6a"
description: >
  A garage workbench holding a jug of Castrol motor oil, a jug of green
  antifreeze, a red plastic gas can, a Maglite flashlight, a pair of pliers,
  a roll of duct tape, a bag of zip ties, a tire pressure gauge, a funnel, a
  pair of rubber gloves, a pack of Duracell AA batteries and a bungee cord.
requests:
  - text: Power's just gone out and I can't see a thing in here.
    kind: need
    targets: [flashlight-1]
  - text: I need something to jump-start the car with.
    kind: use
    targets: []
    why: There are no jumper cables or jump pack; AA batteries can't start a car.
  - text: Grab me the Duracells.
    kind: brand
    targets: [pack-1]
  - text: One of the car fluids, doesn't matter which.
    kind: category
    targets: [jug-1, jug-2, gascan-1]
    why: Motor oil, antifreeze and gasoline are all fluids a car takes.
  - text: Not the oil, the other jug.
    kind: negation
    targets: [jug-2]
  - text: I need something with a bit of stretch in it.
    kind: property
    targets: [cord-1, gloves-1]
    why: The bungee cord stretches, and so do rubber gloves.
  - text: Zip ties or duct tape, whatever you can reach.
    kind: alternative
    targets: [bag-1, tape-1]
  - text: Hand me that red thing.
    kind: reference
    targets: [gascan-1]
    why: The gas can is the only thing described as red.
objects:
  - id: jug-1
    category: jug
    brand: castrol
    contents: motor oil
    position: [-0.5, 0.5, 0.15]
  - id: jug-2
    category: jug
    contents: antifreeze
    color: green
    position: [-0.35, 0.5, 0.15]
  - id: gascan-1
    category: gas can
    contents: gasoline
    color: red
    material: plastic
    position: [-0.15, 0.55, 0.15]
  - id: flashlight-1
    category: flashlight
    brand: maglite
    position: [0.0, 0.2, 0.02]
  - id: pliers-1
    category: pliers
    position: [0.1, 0.25, 0.01]
  - id: tape-1
    category: duct tape
    position: [0.2, 0.35, 0.03]
  - id: bag-1
    category: bag
    contents: zip ties
    position: [0.3, 0.3, 0.02]
  - id: gauge-1
    category: tire pressure gauge
    position: [0.35, 0.15, 0.01]
  - id: funnel-1
    category: funnel
    position: [0.45, 0.45, 0.08]
  - id: gloves-1
    category: gloves
    material: rubber
    position: [0.55, 0.25, 0.01]
  - id: pack-1
    category: pack
    brand: duracell
    contents: aa batteries
    position: [-0.25, 0.2, 0.01]
  - id: cord-1
    category: bungee cord
    position: [-0.4, 0.2, 0.01]
