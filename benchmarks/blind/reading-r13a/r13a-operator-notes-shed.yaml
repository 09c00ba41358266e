name: r13a-operator-notes-shed
batch: "reading-r13a"
style: "operator-notes"
description: >
  Potting bench in garden shed, viewed from the door. Left: 2 terracotta pots,
  nested, small one inside the large one. Centre: open bag of compost with a
  trowel stuck in it. Right: green watering can, about half full. Front right:
  pair of gardening gloves, secateurs (red handles) placed on top of the gloves.
  Along back edge, left to right: 3 seed packets - tomato, basil, carrot.
requests:
  - text: "the small pot"
    targets: [pot-2]
  - text: "a terracotta pot"
    targets: [pot-1, pot-2]
  - text: "the basil seeds"
    targets: [packet-2]
  - text: "one of the seed packets"
    targets: [packet-1, packet-2, packet-3]
  - text: "my gloves"
    targets: [gloves-1]
  - text: "the trowel"
    targets: [trowel-1]
objects:
  - id: pot-1
    category: pot
    position: [-0.40, 0.35, 0.08]
    material: terracotta
    size: 2
  - id: pot-2
    category: pot
    position: [-0.40, 0.35, 0.10]
    in: pot-1
    material: terracotta
    size: 1
  - id: bag-1
    category: bag
    position: [0.00, 0.40, 0.15]
    contents: compost
    state: open
  - id: trowel-1
    category: trowel
    position: [0.02, 0.40, 0.25]
    in: bag-1
  - id: can-1
    category: watering can
    position: [0.42, 0.45, 0.15]
    color: green
    state: half full
  - id: gloves-1
    category: gloves
    position: [0.35, 0.15, 0.015]
    kind: gardening
  - id: secateurs-1
    category: secateurs
    position: [0.35, 0.15, 0.04]
    rests_on: gloves-1
    color: red
  - id: packet-1
    category: seed packet
    position: [-0.20, 0.72, 0.005]
    kind: tomato
  - id: packet-2
    category: seed packet
    position: [0.00, 0.72, 0.005]
    kind: basil
  - id: packet-3
    category: seed packet
    position: [0.20, 0.72, 0.005]
    kind: carrot
