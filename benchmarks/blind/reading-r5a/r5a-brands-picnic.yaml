name: r5a-brands-picnic
batch: "reading-r5a"
style: "brands"
description: >
  Picnic table out in the garden: a jar of Nutella, a box of Cheerios, two
  cans of Heinz beans, a bottle of Tabasco, a tub of Ben & Jerry's cookie
  dough that's melting fast, a Brita jug and a packet of Oreos.
requests:
  - text: pass the Nutella
    targets: [jar-1]
  - text: a can of beans
    targets: [can-1, can-2]
  - text: the Tabasco
    targets: [bottle-1]
  - text: the ice cream before it melts
    targets: [tub-1]
  - text: a Pepsi
    targets: []
  - text: the Cheerios
    targets: [box-1]
  - text: the Oreos
    targets: [packet-1]
objects:
  - {id: jar-1, category: jar, position: [-0.40, 0.30, 0.05], brand: nutella}
  - {id: box-1, category: box, position: [-0.20, 0.55, 0.13], brand: cheerios}
  - {id: can-1, category: can, position: [0.00, 0.25, 0.05], brand: heinz, contents: beans}
  - {id: can-2, category: can, position: [0.08, 0.25, 0.05], brand: heinz, contents: beans}
  - {id: bottle-1, category: bottle, position: [0.25, 0.20, 0.06], brand: tabasco}
  - {id: tub-1, category: tub, position: [0.35, 0.40, 0.05], brand: "ben & jerry's", flavor: cookie dough, state: melting}
  - {id: jug-1, category: jug, position: [0.10, 0.55, 0.12], brand: brita}
  - {id: packet-1, category: packet, position: [-0.10, 0.12, 0.02], brand: oreo}
