name: r10a-brands-kitchen
batch: "reading-r10a"
style: "brands"
description: >
  On the counter by the kettle there's a box of Cheerios, a squeezy bottle of Heinz ketchup, a
  jar of Nutella with the lid off, a little bottle of Tabasco, a Kit Kat, a tub of Lurpak and
  two tubes of Pringles, one sour cream and onion and one original.
requests:
  - text: the ketchup
    targets: [bottle-1]
  - text: the Pringles
    targets: [tube-1, tube-2]
  - text: pass me the sour cream ones
    targets: [tube-1]
  - text: the hot sauce
    targets: [bottle-2]
  - text: the Nutella
    targets: [jar-1]
  - text: can I have the butter
    targets: [tub-1]
  - text: the Kit Kat
    targets: [bar-1]
objects:
  - id: box-1
    category: box
    position: [-0.45, 0.6, 0.15]
    brand: cheerios
  - id: bottle-1
    category: bottle
    position: [-0.25, 0.45, 0.1]
    brand: heinz
    contents: ketchup
    kind: squeezy
  - id: jar-1
    category: jar
    position: [-0.05, 0.4, 0.06]
    brand: nutella
    state: "lid off"
  - id: bottle-2
    category: bottle
    position: [0.1, 0.5, 0.05]
    brand: tabasco
  - id: bar-1
    category: chocolate bar
    position: [0.0, 0.15, 0.01]
    brand: kit kat
  - id: tub-1
    category: tub
    position: [0.25, 0.25, 0.03]
    brand: lurpak
  - id: tube-1
    category: tube
    position: [0.35, 0.6, 0.12]
    brand: pringles
    flavor: sour cream and onion
  - id: tube-2
    category: tube
    position: [0.45, 0.6, 0.12]
    brand: pringles
    flavor: original
