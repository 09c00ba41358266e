name: r9a-brands-fridge
batch: "reading-r9a"
style: "brands"
description: >
  On the counter there's a can of Coke, a Diet Coke next to it, a bottle of Heinz ketchup, a jar of
  Nutella and a box of Cheerios at the back. Someone left a Pepsi there too, half drunk.
requests:
  - text: the Diet Coke
    targets: [can-2]
  - text: a can of coke
    targets: [can-1, can-2]
  - text: the ketchup
    targets: [bottle-1]
  - text: the Nutella
    targets: [jar-1]
  - text: something fizzy to drink
    targets: [can-1, can-2, can-3]
  - text: the Cheerios
    targets: [box-1]
objects:
  - id: can-1
    category: can
    position: [-0.30, 0.20, 0.06]
    brand: coca-cola
  - id: can-2
    category: can
    position: [-0.22, 0.20, 0.06]
    brand: diet coke
  - id: bottle-1
    category: bottle
    position: [0.0, 0.25, 0.10]
    brand: heinz
    contents: ketchup
  - id: jar-1
    category: jar
    position: [0.20, 0.25, 0.06]
    brand: nutella
  - id: box-1
    category: box
    position: [0.0, 0.55, 0.15]
    brand: cheerios
  - id: can-3
    category: can
    position: [0.35, 0.15, 0.06]
    brand: pepsi
    state: half drunk
