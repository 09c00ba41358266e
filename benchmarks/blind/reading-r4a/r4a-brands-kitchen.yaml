name: r4a-brands-kitchen
batch: "reading-r4a"
style: "brands"
description: >
  Breakfast counter: a box of Cheerios, a jar of Nutella with the lid off and a
  knife stuck in it, Heinz ketchup, two cans of Coke and a Diet Coke, the Brita
  jug, and a bag of Lavazza. Oh, and a tub of Lurpak, open.
requests:
  - text: "the Nutella"
    targets: [jar-1]
  - text: "the Diet Coke"
    targets: [can-3]
  - text: "a Coke, not the diet one"
    targets: [can-1, can-2]
  - text: "ketchup"
    targets: [bottle-1]
  - text: "the coffee"
    targets: [bag-1]
  - text: "the knife"
    targets: [knife-1]
  - text: "a can"
    targets: [can-1, can-2, can-3]
objects:
  - id: box-1
    category: box
    position: [-0.4, 0.55, 0.15]
    brand: cheerios
  - id: jar-1
    category: jar
    position: [-0.2, 0.35, 0.06]
    brand: nutella
    lid: "off"
  - id: knife-1
    category: knife
    position: [-0.2, 0.35, 0.12]
    in: jar-1
  - id: bottle-1
    category: bottle
    position: [0.0, 0.5, 0.1]
    brand: heinz
    contents: ketchup
  - id: can-1
    category: can
    position: [0.15, 0.4, 0.06]
    brand: coca-cola
  - id: can-2
    category: can
    position: [0.22, 0.4, 0.06]
    brand: coca-cola
  - id: can-3
    category: can
    position: [0.29, 0.4, 0.06]
    brand: coca-cola
    kind: diet
  - id: jug-1
    category: jug
    position: [0.35, 0.65, 0.12]
    brand: brita
  - id: bag-1
    category: bag
    position: [0.45, 0.35, 0.08]
    brand: lavazza
  - id: tub-1
    category: tub
    position: [0.1, 0.2, 0.04]
    brand: lurpak
    state: open
