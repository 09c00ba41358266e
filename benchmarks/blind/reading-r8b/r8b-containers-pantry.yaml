name: r8b-containers-pantry
batch: "reading-r8b"
style: "containers"
description: >
  I've put everything from the pantry clear-out on the kitchen table. There's
  a jar of honey, a jar of strawberry jam that's nearly empty, and two tins of
  tomatoes. The big wicker basket has three onions and a head of garlic in it,
  and a paper bag next to it holds four potatoes. There's a small tupperware
  box of leftover pasta with the lid on, and the teapot, which I think still
  has a couple of tea bags in it.
requests:
  - text: the honey
    targets: [jar-1]
  - text: a tin of tomatoes
    targets: [tin-1, tin-2]
  - text: grab me an onion
    targets: [onion-1, onion-2, onion-3]
  - text: a potato
    targets: [potato-1, potato-2, potato-3, potato-4]
  - text: the jam
    targets: [jar-2]
  - text: the garlic
    targets: [garlic-1]
  - text: the leftover pasta
    targets: [box-1]
objects:
  - id: jar-1
    category: jar
    contents: honey
    position: [-0.45, 0.2, 0.06]
  - id: jar-2
    category: jar
    contents: jam
    flavor: strawberry
    state: nearly empty
    position: [-0.35, 0.2, 0.06]
  - id: tin-1
    category: tin
    contents: tomatoes
    position: [-0.2, 0.2, 0.055]
  - id: tin-2
    category: tin
    contents: tomatoes
    position: [-0.12, 0.2, 0.055]
  - id: basket-1
    category: basket
    material: wicker
    size: big
    position: [0.0, 0.55, 0.08]
  - id: onion-1
    category: onion
    in: basket-1
    position: [-0.05, 0.53, 0.05]
  - id: onion-2
    category: onion
    in: basket-1
    position: [0.0, 0.57, 0.05]
  - id: onion-3
    category: onion
    in: basket-1
    position: [0.05, 0.53, 0.05]
  - id: garlic-1
    category: garlic
    in: basket-1
    position: [0.03, 0.6, 0.05]
  - id: bag-1
    category: bag
    material: paper
    position: [0.25, 0.55, 0.1]
  - id: potato-1
    category: potato
    in: bag-1
    position: [0.23, 0.54, 0.04]
  - id: potato-2
    category: potato
    in: bag-1
    position: [0.27, 0.54, 0.04]
  - id: potato-3
    category: potato
    in: bag-1
    position: [0.25, 0.57, 0.04]
  - id: potato-4
    category: potato
    in: bag-1
    position: [0.25, 0.55, 0.09]
  - id: box-1
    category: box
    kind: tupperware
    size: small
    contents: pasta
    state: lid on
    position: [0.2, 0.2, 0.04]
  - id: teapot-1
    category: teapot
    contents: tea bags
    position: [0.45, 0.3, 0.08]
