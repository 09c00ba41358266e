name: r7a-containers-craft
batch: "reading-r7a"
style: "containers"
description: >
  On my craft table there's an old biscuit tin full of buttons and a mason jar with three paintbrushes standing up in it, one fat and two thin.
  There's a wicker basket with a cloth bag inside, and in the bag are a ball of blue yarn and a crochet hook.
  The glue gun is lying beside the basket, and there's a little box of pins at the front.
requests:
  - text: I need the buttons
    targets: [tin-1]
  - text: a thin brush
    targets: [brush-2, brush-3]
  - text: the blue yarn
    targets: [yarn-1]
  - text: could you pass the crochet hook
    targets: [hook-1]
  - text: the pins
    targets: [box-1]
  - text: the cloth bag
    targets: [bag-1]
  - text: a paintbrush
    targets: [brush-1, brush-2, brush-3]
objects:
  - id: tin-1
    category: tin
    kind: biscuit
    contents: buttons
    position: [-0.40, 0.45, 0.04]
  - id: jar-1
    category: jar
    kind: mason
    position: [-0.15, 0.50, 0.07]
  - id: brush-1
    category: paintbrush
    thickness: fat
    position: [-0.16, 0.50, 0.12]
    in: jar-1
  - id: brush-2
    category: paintbrush
    thickness: thin
    position: [-0.14, 0.51, 0.12]
    in: jar-1
  - id: brush-3
    category: paintbrush
    thickness: thin
    position: [-0.15, 0.49, 0.12]
    in: jar-1
  - id: basket-1
    category: basket
    material: wicker
    position: [0.25, 0.50, 0.08]
  - id: bag-1
    category: bag
    material: cloth
    position: [0.25, 0.50, 0.08]
    in: basket-1
  - id: yarn-1
    category: yarn
    color: blue
    position: [0.24, 0.50, 0.07]
    in: bag-1
  - id: hook-1
    category: crochet hook
    position: [0.27, 0.50, 0.06]
    in: bag-1
  - id: gun-1
    category: glue gun
    position: [0.45, 0.35, 0.04]
  - id: box-1
    category: box
    contents: pins
    position: [0.00, 0.10, 0.015]
