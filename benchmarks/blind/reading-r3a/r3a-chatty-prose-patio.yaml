name: "r3a-chatty-prose-patio"
style: "chatty-prose"
batch: "reading-r3a"
description: >
  We spent the whole morning out in the garden before it got too hot. My
  neighbour Ken kept leaning over the fence to tell me I was planting the
  tomatoes too close together, which, fine, he's probably right, he usually is.
  Anyway the patio table is covered now. There are two terracotta pots; the
  bigger one has a basil plant in it and the smaller one is still empty because
  I ran out of compost. A trowel is lying between them. The watering can is at
  the far end of the table, I keep meaning to put it back in the shed. There's a
  packet of tomato seeds near the front, and my glass of lemonade on the front
  left, which has probably got a wasp in it by now. Ken's dog dug up half the
  lawn last week, but that's another story.
requests:
  - text: "the empty pot"
    targets: ["pot-2"]
  - text: "bring me the basil"
    targets: ["plant-1"]
  - text: "the bigger pot"
    targets: ["pot-1"]
  - text: "my drink"
    targets: ["glass-1"]
  - text: "the seeds"
    targets: ["packet-1"]
objects:
  - id: "pot-1"
    category: "pot"
    position: [-0.25, 0.45, 0.09]
    material: "terracotta"
    size: 2
  - id: "plant-1"
    category: "plant"
    position: [-0.25, 0.45, 0.20]
    in: "pot-1"
    kind: "basil"
  - id: "pot-2"
    category: "pot"
    position: [0.20, 0.45, 0.06]
    material: "terracotta"
    size: 1
    state: "empty"
  - id: "trowel-1"
    category: "trowel"
    position: [0.00, 0.45, 0.02]
  - id: "can-1"
    category: "watering can"
    position: [0.00, 0.82, 0.12]
  - id: "packet-1"
    category: "packet"
    position: [0.10, 0.15, 0.005]
    contents: "tomato seeds"
  - id: "glass-1"
    category: "glass"
    position: [-0.35, 0.18, 0.06]
    contents: "lemonade"
