name: r13a-digits-deli
batch: "reading-r13a"
style: "digits"
description: >
  Deli counter: 1 wicker basket with 6 bread rolls, 2 jars of olives (1 green,
  1 black), a pair of tongs, 3 paper bags folded flat in a little pile, 1 price
  gun and 1 card machine at the far right.
requests:
  - text: "a bread roll"
    targets: [roll-1, roll-2, roll-3, roll-4, roll-5, roll-6]
  - text: "the black olives"
    targets: [jar-2]
  - text: "a jar of olives"
    targets: [jar-1, jar-2]
  - text: "tongs"
    targets: [tongs-1]
  - text: "a paper bag"
    targets: [bag-1, bag-2, bag-3]
  - text: "the card machine"
    targets: [reader-1]
objects:
  - id: basket-1
    category: basket
    position: [-0.35, 0.40, 0.06]
    material: wicker
  - id: roll-1
    category: roll
    position: [-0.40, 0.37, 0.08]
    in: basket-1
    kind: bread
  - id: roll-2
    category: roll
    position: [-0.35, 0.37, 0.08]
    in: basket-1
    kind: bread
  - id: roll-3
    category: roll
    position: [-0.30, 0.37, 0.08]
    in: basket-1
    kind: bread
  - id: roll-4
    category: roll
    position: [-0.40, 0.43, 0.08]
    in: basket-1
    kind: bread
  - id: roll-5
    category: roll
    position: [-0.35, 0.43, 0.08]
    in: basket-1
    kind: bread
  - id: roll-6
    category: roll
    position: [-0.30, 0.43, 0.08]
    in: basket-1
    kind: bread
  - id: jar-1
    category: jar
    position: [-0.05, 0.50, 0.07]
    contents: olives
    color: green
  - id: jar-2
    category: jar
    position: [0.05, 0.50, 0.07]
    contents: olives
    color: black
  - id: tongs-1
    category: tongs
    position: [0.00, 0.20, 0.015]
  - id: bag-1
    category: bag
    position: [0.25, 0.25, 0.002]
    material: paper
    state: folded flat
  - id: bag-2
    category: bag
    position: [0.25, 0.25, 0.006]
    rests_on: bag-1
    material: paper
    state: folded flat
  - id: bag-3
    category: bag
    position: [0.25, 0.25, 0.010]
    rests_on: bag-2
    material: paper
    state: folded flat
  - id: price-gun-1
    category: price gun
    position: [0.30, 0.55, 0.04]
  - id: reader-1
    category: card machine
    position: [0.55, 0.40, 0.03]
