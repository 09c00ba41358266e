name: r12b-brands-kitchen
batch: "reading-r12b"
style: "brands"
description: >
  Breakfast stuff is still out: a box of Cheerios, a jar of Nutella with a knife
  sticking out of it, a carton of Tropicana orange juice, the Heinz ketchup
  bottle, a tub of Lurpak, two cans of Red Bull and one Nespresso pod that never
  made it into the machine. My Le Creuset mug is next to the Nutella.
requests:
  - text: a Red Bull
    targets: [can-1, can-2]
  - text: pass the cereal
    targets: [box-1]
  - text: the ketchup
    targets: [bottle-1]
  - text: where's the Nutella
    targets: [jar-1]
  - text: the butter please
    targets: [tub-1]
  - text: a can of Pepsi
    targets: []
objects:
  - id: box-1
    category: box
    position: [-0.4, 0.55, 0.15]
    brand: cheerios
  - id: jar-1
    category: jar
    position: [-0.1, 0.35, 0.06]
    brand: nutella
  - id: knife-1
    category: knife
    position: [-0.1, 0.35, 0.12]
    in: jar-1
  - id: carton-1
    category: carton
    position: [0.15, 0.55, 0.12]
    brand: tropicana
    contents: orange juice
  - id: bottle-1
    category: bottle
    position: [0.3, 0.5, 0.1]
    brand: heinz
    contents: ketchup
  - id: tub-1
    category: tub
    position: [0.05, 0.25, 0.04]
    brand: lurpak
  - id: can-1
    category: can
    position: [0.4, 0.25, 0.06]
    brand: red bull
  - id: can-2
    category: can
    position: [0.47, 0.27, 0.06]
    brand: red bull
  - id: pod-1
    category: pod
    position: [0.25, 0.15, 0.01]
    brand: nespresso
  - id: mug-1
    category: mug
    position: [-0.22, 0.3, 0.05]
    brand: le creuset
