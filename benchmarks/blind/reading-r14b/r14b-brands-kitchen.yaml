name: r14b-brands-kitchen
batch: "reading-r14b"
style: "brands"
description: >-
  Kitchen island after the grocery run, not put away yet. Two bottles of Heinz
  ketchup, one squeezy plastic one and one glass one. A box of Cheerios, a
  carton of Tropicana orange juice, a jar of Nutella, a bag of Cool Ranch
  Doritos and a box of Barilla spaghetti. The Brita jug is full of water, and
  the KitchenAid mixer is in its usual spot in the back corner on the left.
requests:
  - text: the ketchup
    targets: [bottle-1, bottle-2]
  - text: the glass ketchup bottle
    targets: [bottle-2]
  - text: Nutella please
    targets: [jar-1]
  - text: the cereal
    targets: [box-1]
  - text: can you pass the Doritos
    targets: [bag-1]
  - text: the OJ
    targets: [carton-1]
  - text: a box
    targets: [box-1, box-2]
objects:
  - id: bottle-1
    category: bottle
    position: [-0.30, 0.30, 0.09]
    brand: heinz
    contents: ketchup
    material: plastic
    kind: squeezy
  - id: bottle-2
    category: bottle
    position: [-0.20, 0.30, 0.10]
    brand: heinz
    contents: ketchup
    material: glass
  - id: box-1
    category: box
    position: [0.00, 0.35, 0.14]
    brand: cheerios
  - id: carton-1
    category: carton
    position: [0.15, 0.30, 0.12]
    brand: tropicana
    contents: orange juice
  - id: jar-1
    category: jar
    position: [0.30, 0.25, 0.06]
    brand: nutella
  - id: bag-1
    category: bag
    position: [0.40, 0.40, 0.10]
    brand: doritos
    flavor: cool ranch
  - id: box-2
    category: box
    position: [0.20, 0.50, 0.03]
    brand: barilla
    contents: spaghetti
  - id: jug-1
    category: jug
    position: [0.45, 0.65, 0.13]
    brand: brita
    contents: water
    state: full
  - id: mixer-1
    category: mixer
    position: [-0.50, 0.70, 0.18]
    brand: kitchenaid
