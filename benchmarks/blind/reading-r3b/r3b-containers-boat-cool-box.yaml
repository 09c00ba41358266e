name: "r3b-containers-boat-cool-box"
style: "containers"
batch: "reading-r3b"
description: >
  On the fold-out table on the boat: a cool box with its lid sitting on top,
  and inside it two cans of lemonade and a bottle of water. Next to it a
  bucket of ice and a tin of sardines, already opened. And a plastic bag of
  bread for the seagulls, ha.
requests:
  - text: "grab me a can of lemonade"
    targets: ["can-1", "can-2"]
  - text: "the bottle of water"
    targets: ["bottle-1"]
  - text: "pass me the lid of the cool box"
    targets: ["lid-1"]
  - text: "the sardines"
    targets: ["tin-1"]
  - text: "the ice"
    targets: ["bucket-1"]
objects:
  - id: "coolbox-1"
    category: "cool box"
    position: [-0.25, 0.4, 0.15]
  - id: "lid-1"
    category: "lid"
    position: [-0.25, 0.4, 0.31]
    rests_on: "coolbox-1"
  - id: "can-1"
    category: "can"
    position: [-0.3, 0.4, 0.06]
    in: "coolbox-1"
    contents: "lemonade"
  - id: "can-2"
    category: "can"
    position: [-0.22, 0.4, 0.06]
    in: "coolbox-1"
    contents: "lemonade"
  - id: "bottle-1"
    category: "bottle"
    position: [-0.16, 0.4, 0.1]
    in: "coolbox-1"
    contents: "water"
  - id: "bucket-1"
    category: "bucket"
    position: [0.15, 0.45, 0.1]
    contents: "ice"
  - id: "tin-1"
    category: "tin"
    position: [0.3, 0.25, 0.015]
    contents: "sardines"
    state: "open"
  - id: "bag-1"
    category: "bag"
    position: [0.4, 0.55, 0.04]
    material: "plastic"
    contents: "bread"
