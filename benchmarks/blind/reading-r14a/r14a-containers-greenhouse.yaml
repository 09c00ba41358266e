name: r14a-containers-greenhouse
batch: "reading-r14a"
style: "containers"
description: >
  Greenhouse potting bench. A metal bucket on the left with two trowels
  sticking out of it. Watering can next to it, full. An open bag of compost
  at the back. In the middle, a seed tray holding four little pots, each with
  a tomato seedling. A jam jar full of screws on the right, and a flower pot
  with a pair of gloves stuffed into it.
requests:
  - text: a trowel
    targets: [trowel-1, trowel-2]
  - text: my gloves
    targets: [gloves-1]
  - text: one of the seedlings
    targets: [pot-1, pot-2, pot-3, pot-4]
  - text: the screws
    targets: [jar-1]
  - text: the compost
    targets: [bag-1]
  - text: can you get me the hose
    targets: []
objects:
  - id: bucket-1
    category: bucket
    position: [-0.45, 0.30, 0.12]
    material: metal
  - id: trowel-1
    category: trowel
    position: [-0.46, 0.30, 0.18]
    in: bucket-1
  - id: trowel-2
    category: trowel
    position: [-0.44, 0.31, 0.18]
    in: bucket-1
  - id: can-1
    category: watering can
    position: [-0.25, 0.30, 0.15]
    state: full
  - id: bag-1
    category: bag
    position: [0.0, 0.65, 0.15]
    contents: compost
    state: open
  - id: tray-1
    category: seed tray
    position: [0.0, 0.30, 0.03]
  - id: pot-1
    category: pot
    position: [-0.04, 0.27, 0.04]
    in: tray-1
    contents: tomato seedling
    size: little
  - id: pot-2
    category: pot
    position: [0.04, 0.27, 0.04]
    in: tray-1
    contents: tomato seedling
    size: little
  - id: pot-3
    category: pot
    position: [-0.04, 0.33, 0.04]
    in: tray-1
    contents: tomato seedling
    size: little
  - id: pot-4
    category: pot
    position: [0.04, 0.33, 0.04]
    in: tray-1
    contents: tomato seedling
    size: little
  - id: jar-1
    category: jam jar
    position: [0.30, 0.35, 0.06]
    contents: screws
    state: full
  - id: pot-5
    category: flower pot
    position: [0.45, 0.30, 0.07]
  - id: gloves-1
    category: gloves
    position: [0.45, 0.30, 0.10]
    in: pot-5
