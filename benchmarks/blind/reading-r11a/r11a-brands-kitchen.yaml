name: r11a-brands-kitchen
batch: "reading-r11a"
style: "brands"
description: >
  Kitchen counter: Heinz ketchup in the squeezy bottle, a jar of Hellmann's mayo, a box
  of Cheerios, two cans of Heinz baked beans, the Brita jug full of water, a bottle of
  Tabasco and a bag of Tate & Lyle sugar.
requests:
  - text: "the ketchup"
    targets: [bottle-1]
  - text: "something Heinz"
    targets: [bottle-1, can-1, can-2]
  - text: "a can of beans"
    targets: [can-1, can-2]
  - text: "the Brita"
    targets: [jug-1]
  - text: "the hot sauce"
    targets: [bottle-2]
  - text: "mayo"
    targets: [jar-1]
  - text: "the Cheerios"
    targets: [box-1]
objects:
  - id: bottle-1
    category: bottle
    position: [-0.45, 0.4, 0.1]
    brand: heinz
    contents: ketchup
    kind: squeezy
  - id: jar-1
    category: jar
    position: [-0.3, 0.4, 0.06]
    brand: "hellmann's"
    contents: mayo
  - id: box-1
    category: box
    position: [-0.1, 0.6, 0.15]
    brand: cheerios
    contents: cheerios
  - id: can-1
    category: can
    position: [0.05, 0.35, 0.055]
    brand: heinz
    contents: baked beans
  - id: can-2
    category: can
    position: [0.14, 0.35, 0.055]
    brand: heinz
    contents: baked beans
  - id: jug-1
    category: jug
    position: [0.3, 0.6, 0.13]
    brand: brita
    contents: water
    state: full
  - id: bottle-2
    category: bottle
    position: [0.3, 0.3, 0.07]
    brand: tabasco
    contents: tabasco
  - id: bag-1
    category: bag
    position: [0.48, 0.45, 0.08]
    brand: "tate & lyle"
    contents: sugar
