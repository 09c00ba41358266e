name: r11b-brands-kitchen
batch: "reading-r11b"
style: "brands"
description: >
  Left out on the kitchen table: a can of Coke, two tins of Heinz beans, a bottle of Heinz
  ketchup, a tub of Lurpak, a box of Cheerios, a jar of Nutella with a teaspoon stuck in it,
  and the Brita jug, full.
requests:
  - text: a can
    targets: [can-1, tin-1, tin-2]
  - text: the beans
    targets: [tin-1, tin-2]
  - text: anything Heinz
    targets: [tin-1, tin-2, bottle-1]
  - text: the Nutella
    targets: [jar-1]
  - text: the spoon
    targets: [spoon-1]
  - text: a Pepsi
    targets: []
  - text: the water jug
    targets: [jug-1]
objects:
  - {id: can-1, category: can, position: [-0.5, 0.4, 0.06], brand: coca-cola}
  - {id: tin-1, category: tin, position: [-0.3, 0.4, 0.055], brand: heinz, contents: beans}
  - {id: tin-2, category: tin, position: [-0.22, 0.4, 0.055], brand: heinz, contents: beans}
  - {id: bottle-1, category: bottle, position: [0.0, 0.45, 0.1], brand: heinz, contents: ketchup}
  - {id: tub-1, category: tub, position: [0.15, 0.3, 0.04], brand: lurpak}
  - {id: box-1, category: box, position: [0.3, 0.55, 0.15], brand: cheerios}
  - {id: jar-1, category: jar, position: [0.35, 0.25, 0.06], brand: nutella}
  - {id: spoon-1, category: teaspoon, position: [0.35, 0.25, 0.1], in: jar-1}
  - {id: jug-1, category: jug, position: [-0.1, 0.2, 0.13], brand: brita, state: full}
