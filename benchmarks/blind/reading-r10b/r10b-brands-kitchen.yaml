name: r10b-brands-kitchen
batch: "reading-r10b"
style: "brands"
description: >
  Kitchen table after the kids' snack raid: a can of Coke and a can of Diet
  Coke, the Heinz ketchup bottle, a jar of Nutella with a knife still stuck in
  it, the box of Cheerios, the Brita jug and one KitKat that somehow survived.
requests:
  - text: pass me the Diet Coke
    targets: [can-2]
  - text: the ketchup
    targets: [bottle-1]
  - text: can you hand me the Nutella
    targets: [jar-1]
  - text: the Brita
    targets: [jug-1]
  - text: a Pepsi
    targets: []
  - text: a can of coke
    targets: [can-1, can-2]
  - text: the chocolate bar
    targets: [kitkat-1]
objects:
  - id: can-1
    category: can
    position: [-0.35, 0.3, 0.06]
    brand: coca-cola
  - id: can-2
    category: can
    position: [-0.25, 0.3, 0.06]
    brand: coca-cola
    kind: diet
  - id: bottle-1
    category: bottle
    position: [-0.05, 0.45, 0.1]
    brand: heinz
    contents: ketchup
  - id: jar-1
    category: jar
    position: [0.15, 0.3, 0.05]
    brand: nutella
  - id: knife-1
    category: knife
    position: [0.15, 0.3, 0.1]
    in: jar-1
  - id: box-1
    category: cereal box
    position: [0.0, 0.75, 0.15]
    brand: cheerios
  - id: jug-1
    category: jug
    position: [0.4, 0.6, 0.13]
    brand: brita
  - id: kitkat-1
    category: chocolate bar
    position: [0.3, 0.15, 0.01]
    brand: kitkat
