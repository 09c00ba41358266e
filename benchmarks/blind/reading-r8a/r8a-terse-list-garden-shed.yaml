name: r8a-terse-list-garden-shed
batch: "reading-r8a"
style: "terse-list"
description: >
  trowel, ball of twine, three clay pots (one cracked), watering can, two seed packets, secateurs, green kneeling pad
requests:
  - text: hand me one of the clay pots
    targets: [pot-1, pot-2, pot-3]
  - text: the cracked pot
    targets: [pot-2]
  - text: a pot that isn't cracked
    targets: [pot-1, pot-3]
  - text: where are the secateurs, pass them over
    targets: [secateurs-1]
  - text: bring me the hose
    targets: []
  - text: a packet of seeds
    targets: [seed-packet-1, seed-packet-2]
objects:
  - {id: trowel-1, category: trowel, position: [-0.45, 0.25, 0.02]}
  - {id: twine-1, category: twine, position: [-0.30, 0.50, 0.04]}
  - {id: pot-1, category: pot, position: [-0.05, 0.55, 0.06], material: clay}
  - {id: pot-2, category: pot, position: [0.08, 0.55, 0.06], material: clay, state: cracked}
  - {id: pot-3, category: pot, position: [0.21, 0.55, 0.06], material: clay}
  - {id: watering-can-1, category: watering can, position: [0.45, 0.60, 0.15]}
  - {id: seed-packet-1, category: seed packet, position: [0.00, 0.22, 0.005]}
  - {id: seed-packet-2, category: seed packet, position: [0.10, 0.22, 0.005]}
  - {id: secateurs-1, category: secateurs, position: [0.30, 0.25, 0.015]}
  - {id: kneeling-pad-1, category: kneeling pad, position: [-0.20, 0.30, 0.02], color: green}
