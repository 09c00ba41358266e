name: r8b-brands-kitchen
batch: "reading-r8b"
style: "brands"
description: >
  Kitchen table after the shopping got unpacked: a can of Coke, two cans of
  Sprite (one's been opened), a bottle of Heinz ketchup, a jar of Nutella, and
  a box of Cheerios. The Brita jug is about half full. Oh and a packet of
  Oreos, the Double Stuf ones, which are already open, sorry.
requests:
  - text: can I have the Coke
    targets: [can-1]
  - text: a Sprite
    targets: [can-2, can-3]
  - text: the Sprite nobody's opened
    targets: [can-3]
  - text: something fizzy to drink
    targets: [can-1, can-2, can-3]
  - text: the ketchup
    targets: [bottle-1]
  - text: pass the Nutella
    targets: [jar-1]
  - text: the biscuits
    targets: [packet-1]
objects:
  - id: can-1
    category: can
    brand: coca-cola
    position: [-0.4, 0.3, 0.06]
  - id: can-2
    category: can
    brand: sprite
    state: opened
    position: [-0.3, 0.3, 0.06]
  - id: can-3
    category: can
    brand: sprite
    position: [-0.22, 0.32, 0.06]
  - id: bottle-1
    category: bottle
    brand: heinz
    contents: ketchup
    position: [0.0, 0.5, 0.1]
  - id: jar-1
    category: jar
    brand: nutella
    position: [0.15, 0.4, 0.05]
  - id: box-1
    category: box
    brand: cheerios
    position: [0.35, 0.6, 0.15]
  - id: jug-1
    category: jug
    brand: brita
    state: half full
    position: [-0.1, 0.65, 0.12]
  - id: packet-1
    category: packet
    brand: oreo
    kind: double stuf
    state: open
    position: [0.3, 0.2, 0.02]
