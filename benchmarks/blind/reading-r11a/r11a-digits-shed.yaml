name: r11a-digits-shed
batch: "reading-r11a"
style: "digits"
description: >
  Potting bench in the shed has 4 seed packets on it, 2 tomato, 1 basil and 1 carrot.
  Also a pair of secateurs, a couple of trowels, 1 ball of twine, 3 plant labels and a
  2 L watering can at the back.
requests:
  - text: "the basil seeds"
    targets: [packet-3]
  - text: "a packet of tomato seeds"
    targets: [packet-1, packet-2]
  - text: "a trowel"
    targets: [trowel-1, trowel-2]
  - text: "the secateurs"
    targets: [secateurs-1]
  - text: "some twine"
    targets: [twine-1]
  - text: "a plant label"
    targets: [label-1, label-2, label-3]
  - text: "the hose"
    targets: []
objects:
  - id: packet-1
    category: seed packet
    position: [-0.4, 0.2, 0.003]
    kind: tomato
  - id: packet-2
    category: seed packet
    position: [-0.33, 0.22, 0.003]
    kind: tomato
  - id: packet-3
    category: seed packet
    position: [-0.26, 0.2, 0.003]
    kind: basil
  - id: packet-4
    category: seed packet
    position: [-0.19, 0.22, 0.003]
    kind: carrot
  - id: secateurs-1
    category: secateurs
    position: [0.05, 0.25, 0.01]
  - id: trowel-1
    category: trowel
    position: [0.25, 0.3, 0.015]
  - id: trowel-2
    category: trowel
    position: [0.32, 0.35, 0.015]
  - id: twine-1
    category: twine
    position: [0.0, 0.5, 0.04]
    form: ball
  - id: label-1
    category: plant label
    position: [0.45, 0.15, 0.002]
  - id: label-2
    category: plant label
    position: [0.48, 0.16, 0.002]
  - id: label-3
    category: plant label
    position: [0.51, 0.17, 0.002]
  - id: can-1
    category: watering can
    position: [-0.2, 0.7, 0.12]
    volume: 2 L
