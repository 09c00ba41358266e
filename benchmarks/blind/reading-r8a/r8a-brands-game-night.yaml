name: r8a-brands-game-night
batch: "reading-r8a"
style: "brands"
description: >
  Snacks for game night are on the coffee table: a bag of Doritos, two cans of Sprite, a Diet
  Coke, a jar of Nutella with a spoon stuck in it, a box of Oreos, a tube of sour cream and onion
  Pringles and three bottles of Heineken.
requests:
  - text: a Sprite
    targets: [can-1, can-2]
  - text: chuck me a beer
    targets: [bottle-1, bottle-2, bottle-3]
  - text: the Pringles
    targets: [tube-1]
  - text: a can of something
    targets: [can-1, can-2, can-3]
  - text: the Diet Coke
    targets: [can-3]
  - text: pass the Nutella
    targets: [jar-1]
  - text: the spoon
    targets: [spoon-1]
objects:
  - {id: bag-1, category: bag, position: [-0.35, 0.40, 0.05], brand: doritos}
  - {id: can-1, category: can, position: [-0.15, 0.25, 0.06], brand: sprite}
  - {id: can-2, category: can, position: [-0.08, 0.25, 0.06], brand: sprite}
  - {id: can-3, category: can, position: [0.00, 0.25, 0.06], brand: coca-cola, kind: diet}
  - {id: jar-1, category: jar, position: [0.15, 0.45, 0.06], brand: nutella}
  - {id: spoon-1, category: spoon, position: [0.15, 0.45, 0.12], in: jar-1}
  - {id: box-1, category: box, position: [0.30, 0.45, 0.04], brand: oreo}
  - {id: tube-1, category: tube, position: [0.35, 0.25, 0.04], brand: pringles, flavor: sour cream and onion}
  - {id: bottle-1, category: bottle, position: [-0.20, 0.60, 0.11], brand: heineken}
  - {id: bottle-2, category: bottle, position: [-0.10, 0.60, 0.11], brand: heineken}
  - {id: bottle-3, category: bottle, position: [0.00, 0.60, 0.11], brand: heineken}
