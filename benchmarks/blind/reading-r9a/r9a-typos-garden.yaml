name: r9a-typos-garden
batch: "reading-r9a"
style: "typos"
description: >
  Potting bench in teh shed: a trowl, secateurs with red handels, a spray botle of plant food and three
  seed packts in a row, tomatos on the left, then carots, then letuce on the rigth. Oh and an old margarin
  tub full of string.
requests:
  - text: the trowel
    targets: [trowel-1]
  - text: the carrot seeds
    targets: [packet-2]
  - text: a seed packet
    targets: [packet-1, packet-2, packet-3]
  - text: the secateurs
    targets: [secateurs-1]
  - text: the tub of string
    targets: [tub-1]
  - text: the watering can
    targets: []
objects:
  - id: trowel-1
    category: trowel
    position: [-0.40, 0.25, 0.02]
  - id: secateurs-1
    category: secateurs
    position: [-0.20, 0.15, 0.02]
    color: red
  - id: bottle-1
    category: spray bottle
    position: [0.0, 0.45, 0.12]
    contents: plant food
  - id: packet-1
    category: seed packet
    position: [0.15, 0.20, 0.005]
    kind: tomato
  - id: packet-2
    category: seed packet
    position: [0.25, 0.20, 0.005]
    kind: carrot
  - id: packet-3
    category: seed packet
    position: [0.35, 0.20, 0.005]
    kind: lettuce
  - id: tub-1
    category: tub
    position: [0.40, 0.45, 0.05]
    contents: string
    kind: margarine
    state: old
