name: r9b-brands-kitchen
batch: "reading-r9b"
style: "brands"
description: >
  Kitchen table this morning: two boxes of Cheerios, a jar of Nutella, a carton of Tropicana, a
  Heinz ketchup bottle, and a bag of Lay's. My Starbucks tumbler is there too, and a Pepsi that
  somebody left open.
requests:
  - text: the Nutella
    targets: [jar-1]
  - text: a box of cereal
    targets: [box-1, box-2]
  - text: the maple syrup
    targets: []
  - text: the open Pepsi
    targets: [can-1]
  - text: the chips
    targets: [bag-1]
  - text: the ketchup
    targets: [bottle-1]
objects:
  - {id: box-1, category: box, brand: cheerios, position: [-0.35, 0.4, 0.12]}
  - {id: box-2, category: box, brand: cheerios, position: [-0.25, 0.4, 0.12]}
  - {id: jar-1, category: jar, brand: nutella, position: [-0.05, 0.3, 0.05]}
  - {id: carton-1, category: carton, brand: tropicana, position: [0.1, 0.4, 0.12]}
  - {id: bottle-1, category: bottle, brand: heinz, contents: ketchup, position: [0.25, 0.35, 0.1]}
  - {id: bag-1, category: bag, brand: lay's, position: [0.3, 0.15, 0.05]}
  - {id: tumbler-1, category: tumbler, brand: starbucks, position: [-0.2, 0.1, 0.08]}
  - {id: can-1, category: can, brand: pepsi, state: open, position: [0.05, 0.1, 0.06]}
