name: r7b-brands-kitchen
batch: "reading-r7b"
style: "brands"
description: >
  The snack end of the kitchen table has gotten out of hand. Two cans of Heinz
  beans, a jar of Nutella with the knife still in it, a box of Cheerios, a
  bottle of Heinz ketchup and the Brita jug. The KitchenAid mixer is pushed to
  the back. Oh and there are two packets of Oreos, one already opened.
requests:
  - text: something Heinz
    targets: [can-1, can-2, bottle-1]
  - text: the ketchup
    targets: [bottle-1]
  - text: the opened packet of Oreos
    targets: [packet-1]
  - text: a can of beans
    targets: [can-1, can-2]
  - text: the Nutella
    targets: [jar-1]
  - text: the Brita
    targets: [jug-1]
  - text: the knife
    targets: [knife-1]
objects:
  - id: can-1
    category: can
    position: [-0.40, 0.30, 0.06]
    brand: heinz
    contents: beans
  - id: can-2
    category: can
    position: [-0.32, 0.30, 0.06]
    brand: heinz
    contents: beans
  - id: jar-1
    category: jar
    position: [-0.10, 0.25, 0.06]
    brand: nutella
  - id: knife-1
    category: knife
    position: [-0.10, 0.25, 0.10]
    in: jar-1
  - id: box-1
    category: box
    position: [0.10, 0.40, 0.13]
    brand: cheerios
  - id: bottle-1
    category: bottle
    position: [0.25, 0.30, 0.10]
    brand: heinz
    contents: ketchup
  - id: jug-1
    category: jug
    position: [0.45, 0.35, 0.13]
    brand: brita
  - id: mixer-1
    category: mixer
    position: [0.0, 0.75, 0.18]
    brand: kitchenaid
  - id: packet-1
    category: packet
    position: [-0.30, 0.55, 0.03]
    brand: oreo
    state: opened
  - id: packet-2
    category: packet
    position: [-0.15, 0.55, 0.03]
    brand: oreo
