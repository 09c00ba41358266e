name: r14b-containers-pantry
batch: "reading-r14b"
style: "containers"
description: >-
  Everything from the pantry is out on the kitchen counter while I wipe the
  shelves. There's a jar of honey, a jar of peanut butter, two tins of chickpeas
  and one tin of tomatoes. A wire basket holds three onions, and next to it is a
  paper bag of flour. The big glass jar of rice has its lid off; the lid is just
  lying beside it. At the back there's the ceramic garlic pot with its lid on,
  and there are two bulbs of garlic inside.
requests:
  - text: the honey
    targets: [jar-1]
  - text: a tin of chickpeas
    targets: [tin-1, tin-2]
  - text: grab me an onion
    targets: [onion-1, onion-2, onion-3]
  - text: a bulb of garlic
    targets: [garlic-1, garlic-2]
  - text: one of the tins
    targets: [tin-1, tin-2, tin-3]
  - text: the rice
    targets: [jar-3]
objects:
  - id: jar-1
    category: jar
    position: [-0.45, 0.30, 0.05]
    contents: honey
  - id: jar-2
    category: jar
    position: [-0.35, 0.30, 0.05]
    contents: peanut butter
  - id: tin-1
    category: tin
    position: [-0.20, 0.25, 0.05]
    contents: chickpeas
  - id: tin-2
    category: tin
    position: [-0.12, 0.25, 0.05]
    contents: chickpeas
  - id: tin-3
    category: tin
    position: [-0.04, 0.25, 0.05]
    contents: tomatoes
  - id: basket-1
    category: basket
    position: [0.15, 0.30, 0.06]
    material: wire
  - id: onion-1
    category: onion
    position: [0.12, 0.30, 0.05]
    in: basket-1
  - id: onion-2
    category: onion
    position: [0.18, 0.30, 0.05]
    in: basket-1
  - id: onion-3
    category: onion
    position: [0.15, 0.33, 0.08]
    in: basket-1
  - id: bag-1
    category: bag
    position: [0.32, 0.30, 0.10]
    material: paper
    contents: flour
  - id: jar-3
    category: jar
    position: [0.45, 0.45, 0.12]
    material: glass
    size: big
    contents: rice
    state: open
  - id: lid-1
    category: lid
    position: [0.50, 0.30, 0.01]
  - id: pot-1
    category: pot
    position: [0.00, 0.65, 0.07]
    material: ceramic
    kind: garlic
  - id: lid-2
    category: lid
    position: [0.00, 0.65, 0.14]
    rests_on: pot-1
  - id: garlic-1
    category: garlic
    position: [-0.02, 0.65, 0.05]
    in: pot-1
  - id: garlic-2
    category: garlic
    position: [0.02, 0.65, 0.05]
    in: pot-1
