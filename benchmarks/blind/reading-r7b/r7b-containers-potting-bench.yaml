name: r7b-containers-potting-bench
batch: "reading-r7b"
style: "containers"
description: >
  Potting bench in the garden shed. There's a bucket with three trowels
  standing in it, a bag of compost, and a tray of seedlings. A shoebox full of
  seed packets. The terracotta pot has a saucer upside down on top of it, and
  the spare gloves are in the pot under the saucer. Tin of slug pellets, lid
  on.
requests:
  - text: a trowel
    targets: [trowel-1, trowel-2, trowel-3]
  - text: the spare gloves
    targets: [gloves-1]
  - text: the compost
    targets: [bag-1]
  - text: the seed packets
    targets: [box-1]
  - text: the secateurs
    targets: []
  - text: the seedlings
    targets: [tray-1]
objects:
  - id: bucket-1
    category: bucket
    position: [-0.40, 0.50, 0.13]
  - id: trowel-1
    category: trowel
    position: [-0.42, 0.50, 0.20]
    in: bucket-1
  - id: trowel-2
    category: trowel
    position: [-0.40, 0.52, 0.20]
    in: bucket-1
  - id: trowel-3
    category: trowel
    position: [-0.38, 0.49, 0.20]
    in: bucket-1
  - id: bag-1
    category: bag
    position: [-0.10, 0.60, 0.12]
    contents: compost
  - id: tray-1
    category: tray
    position: [0.15, 0.35, 0.04]
    contents: seedlings
  - id: box-1
    category: shoebox
    position: [0.40, 0.55, 0.06]
    contents: seed packets
  - id: pot-1
    category: pot
    position: [0.40, 0.20, 0.08]
    material: terracotta
  - id: saucer-1
    category: saucer
    position: [0.40, 0.20, 0.17]
    rests_on: pot-1
    state: upside down
  - id: gloves-1
    category: gloves
    position: [0.40, 0.20, 0.06]
    in: pot-1
    state: spare
  - id: tin-1
    category: tin
    position: [-0.10, 0.20, 0.05]
    contents: slug pellets
    state: lid on
