name: "r2-containers-picnic"
batch: "reading-r2"
style: "containers"
description: "Picnic things on the garden table. On the left a cool box with its lid on, and four cans of lemonade inside it. In the middle a basket holding two bags of crisps and a punnet of strawberries. On the right, behind the basket, a thermos of tea. At the front, a plastic box of cherry tomatoes with the lid off - the lid is lying beside it, to the right."
requests:
  - text: "a can of lemonade"
    targets: ["can-1", "can-2", "can-3", "can-4"]
  - text: "the strawberries"
    targets: ["punnet-1"]
  - text: "a lid"
    targets: ["lid-cool", "lid-box"]
  - text: "something hot to drink"
    targets: ["thermos-1"]
objects:
  - id: "coolbox-1"
    category: "cool box"
    position: [-0.3, 0.5, 0.12]
  - id: "lid-cool"
    category: "lid"
    position: [-0.3, 0.5, 0.25]
    rests_on: "coolbox-1"
  - id: "can-1"
    category: "can"
    position: [-0.35, 0.46, 0.07]
    in: "coolbox-1"
    contents: "lemonade"
  - id: "can-2"
    category: "can"
    position: [-0.25, 0.46, 0.07]
    in: "coolbox-1"
    contents: "lemonade"
  - id: "can-3"
    category: "can"
    position: [-0.35, 0.54, 0.07]
    in: "coolbox-1"
    contents: "lemonade"
  - id: "can-4"
    category: "can"
    position: [-0.25, 0.54, 0.07]
    in: "coolbox-1"
    contents: "lemonade"
  - id: "basket-1"
    category: "basket"
    position: [0.1, 0.55, 0.08]
  - id: "bag-1"
    category: "bag"
    position: [0.05, 0.55, 0.06]
    in: "basket-1"
    contents: "crisp"
  - id: "bag-2"
    category: "bag"
    position: [0.1, 0.58, 0.06]
    in: "basket-1"
    contents: "crisp"
  - id: "punnet-1"
    category: "punnet"
    position: [0.15, 0.52, 0.05]
    in: "basket-1"
    contents: "strawberry"
  - id: "thermos-1"
    category: "thermos"
    position: [0.3, 0.78, 0.12]
    contents: "tea"
  - id: "box-1"
    category: "box"
    position: [0.1, 0.25, 0.03]
    material: "plastic"
    contents: "cherry tomato"
    state: "open"
  - id: "lid-box"
    category: "lid"
    position: [0.25, 0.25, 0.005]
