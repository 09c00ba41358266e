name: r7a-brands-kitchen
batch: "reading-r7a"
style: "brands"
description: >
  Snack end of the kitchen table: a can of Coke, a bottle of Heinz ketchup, a jar of Nutella, a box of Cheerios and a tube of sour cream and onion Pringles.
  There's also a Diet Coke someone left half drunk.
requests:
  - text: grab me a Coke
    targets: [can-1, can-2]
  - text: the regular Coke, not the diet one
    targets: [can-1]
  - text: the ketchup
    targets: [bottle-1]
  - text: pass the Pringles
    targets: [tube-1]
  - text: the Nutella
    targets: [jar-1]
  - text: I fancy some crisps
    targets: [tube-1]
  - text: a Pepsi
    targets: []
objects:
  - id: can-1
    category: can
    brand: coca-cola
    position: [-0.40, 0.30, 0.06]
  - id: can-2
    category: can
    brand: coca-cola
    kind: diet
    state: half drunk
    position: [0.40, 0.15, 0.06]
  - id: bottle-1
    category: bottle
    brand: heinz
    contents: ketchup
    position: [-0.20, 0.45, 0.10]
  - id: jar-1
    category: jar
    brand: nutella
    position: [0.00, 0.45, 0.06]
  - id: box-1
    category: box
    brand: cheerios
    position: [0.20, 0.60, 0.15]
  - id: tube-1
    category: tube
    brand: pringles
    flavor: sour cream and onion
    position: [0.35, 0.40, 0.04]
