name: r1-terse-garden
batch: reading-r1
style: terse-list
description: "Garden table. Watering can at left. 3 terracotta flower pots in a row along the back. Trowel, seed packet, pruning shears in front of the pots."
requests:
  - text: "a flower pot"
    targets: ["pot-1", "pot-2", "pot-3"]
  - text: "the pot on the right"
    targets: ["pot-3"]
  - text: "something to cut with"
    targets: ["shears-1"]
  - text: "the trowel"
    targets: ["trowel-1"]
objects:
  - {id: "wcan-1", category: "watering can", position: [-0.42, 0.35, 0.12]}
  - {id: "pot-1", category: "flower pot", position: [-0.15, 0.62, 0.06], material: "terracotta"}
  - {id: "pot-2", category: "flower pot", position: [0.0, 0.62, 0.06], material: "terracotta"}
  - {id: "pot-3", category: "flower pot", position: [0.15, 0.62, 0.06], material: "terracotta"}
  - {id: "trowel-1", category: "trowel", position: [-0.12, 0.35, 0.02]}
  - {id: "packet-1", category: "seed packet", position: [0.02, 0.35, 0.003]}
  - {id: "shears-1", category: "pruning shears", position: [0.16, 0.35, 0.015]}
