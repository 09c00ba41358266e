name: r4a-containers-pantry
batch: "reading-r4a"
style: "containers"
description: >
  The pantry table: a jar of honey, two tins of tomatoes and a tin of tuna, a
  big pot with its lid on and rice inside, a basket with three potatoes and an
  onion in it, and a paper bag of flour that's already been opened. There's
  also an empty jar without a lid at the front.
requests:
  - text: "a tin of tomatoes"
    targets: [tin-1, tin-2]
  - text: "the rice"
    targets: [pot-1]
  - text: "a potato"
    targets: [potato-1, potato-2, potato-3]
  - text: "pass me the honey"
    targets: [jar-1]
  - text: "a tin"
    targets: [tin-1, tin-2, tin-3]
  - text: "the onion"
    targets: [onion-1]
  - text: "a jar of jam"
    targets: []
objects:
  - id: jar-1
    category: jar
    position: [-0.4, 0.45, 0.06]
    contents: honey
  - id: tin-1
    category: tin
    position: [-0.2, 0.45, 0.05]
    contents: tomatoes
  - id: tin-2
    category: tin
    position: [-0.12, 0.45, 0.05]
    contents: tomatoes
  - id: tin-3
    category: tin
    position: [-0.16, 0.3, 0.02]
    contents: tuna
  - id: pot-1
    category: pot
    position: [0.15, 0.5, 0.1]
    contents: rice
  - id: lid-1
    category: lid
    position: [0.15, 0.5, 0.2]
    rests_on: pot-1
  - id: basket-1
    category: basket
    position: [0.45, 0.4, 0.06]
  - id: potato-1
    category: potato
    position: [0.42, 0.38, 0.06]
    in: basket-1
  - id: potato-2
    category: potato
    position: [0.48, 0.38, 0.06]
    in: basket-1
  - id: potato-3
    category: potato
    position: [0.42, 0.43, 0.06]
    in: basket-1
  - id: onion-1
    category: onion
    position: [0.48, 0.43, 0.06]
    in: basket-1
  - id: bag-1
    category: bag
    position: [0.0, 0.25, 0.1]
    material: paper
    contents: flour
    state: opened
  - id: jar-2
    category: jar
    position: [-0.35, 0.12, 0.04]
    state: empty
    lid: none
