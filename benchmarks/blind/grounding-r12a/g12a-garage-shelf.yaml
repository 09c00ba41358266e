name: g12a-garage-shelf
batch: "grounding-r12a"
description: >
  A garage shelf: a bottle of Castrol motor oil, a jug of green antifreeze, a
  red gas can, an adjustable wrench, a Craftsman socket set, a Maglite
  flashlight, a pack of Duracell AA batteries, a roll of silver duct tape, a
  bag of zip ties, a blue spray bottle of Windex, a roll of paper shop towels
  and a box of black nitrile gloves.
requests:
  - text: "grab me a wrench off the shelf"
    kind: category
    targets: [wrench-1, socket-1]
    why: The socket set's ratchet is a socket wrench, so it counts too.
  - text: "it's pitch black under the car, I can't see a thing"
    kind: need
    targets: [flashlight-1]
  - text: "any kind of tape except duct tape"
    kind: negation
    targets: []
    why: The duct tape is the only tape on the shelf.
  - text: "something to bundle these cables together"
    kind: use
    targets: [zip-ties-1, tape-1]
  - text: "that red can's almost empty, bring it down so I can fill it up"
    kind: reference
    targets: [gas-can-1]
  - text: "the Windex or the shop towels, the windshield's filthy"
    kind: alternative
    targets: [windex-1, towels-1]
  - text: "a car fluid, just not the oil"
    kind: combined
    targets: [antifreeze-1, gas-can-1]
  - text: "is the Maglite up there?"
    kind: brand
    targets: [flashlight-1]
objects:
  - id: oil-1
    category: bottle
    brand: castrol
    contents: motor oil
    position: [-0.55, 0.20, 0.12]
  - id: antifreeze-1
    category: jug
    contents: antifreeze
    color: green
    position: [-0.40, 0.20, 0.15]
  - id: gas-can-1
    category: gas can
    contents: gasoline
    color: red
    position: [-0.20, 0.22, 0.15]
  - id: wrench-1
    category: wrench
    kind: adjustable
    position: [0.00, 0.10, 0.01]
  - id: socket-1
    category: socket set
    brand: craftsman
    position: [0.15, 0.20, 0.04]
  - id: flashlight-1
    category: flashlight
    brand: maglite
    position: [0.30, 0.10, 0.03]
  - id: batteries-1
    category: batteries
    brand: duracell
    kind: aa
    position: [0.38, 0.12, 0.01]
  - id: tape-1
    category: duct tape
    color: silver
    position: [0.45, 0.20, 0.03]
  - id: zip-ties-1
    category: bag
    contents: zip ties
    position: [0.55, 0.15, 0.02]
  - id: windex-1
    category: spray bottle
    brand: windex
    contents: glass cleaner
    color: blue
    position: [0.60, 0.25, 0.12]
  - id: towels-1
    category: shop towels
    material: paper
    position: [-0.05, 0.25, 0.12]
  - id: gloves-1
    category: box
    contents: nitrile gloves
    color: black
    position: [0.25, 0.28, 0.06]
