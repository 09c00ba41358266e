name: r14a-brands-snack-counter
batch: "reading-r14a"
style: "brands"
description: >
  Office kitchen counter after the Friday shop. Two cans of Red Bull on the
  left, a squeezy bottle of Heinz ketchup, and a jar of Nutella with the lid
  half screwed on. A box of Cheerios at the back. Someone's Kit Kat is on top
  of the Cheerios box with a post-it saying "DON'T". An opened pack of
  Oreos, a bottle of Evian, and a Tupperware of leftover pasta on the right.
requests:
  - text: a Red Bull
    targets: [can-1, can-2]
  - text: the ketchup
    targets: [bottle-1]
  - text: a bottle
    targets: [bottle-1, bottle-2]
  - text: the water
    targets: [bottle-2]
  - text: the leftovers
    targets: [tub-1]
  - text: the cereal
    targets: [box-1]
  - text: the Oreos
    targets: [pack-1]
objects:
  - id: can-1
    category: can
    position: [-0.45, 0.30, 0.06]
    brand: red bull
  - id: can-2
    category: can
    position: [-0.38, 0.30, 0.06]
    brand: red bull
  - id: bottle-1
    category: bottle
    position: [-0.25, 0.30, 0.09]
    brand: heinz
    contents: ketchup
    kind: squeezy
  - id: jar-1
    category: jar
    position: [-0.10, 0.30, 0.06]
    brand: nutella
    state: lid half on
  - id: box-1
    category: box
    position: [0.0, 0.60, 0.15]
    brand: cheerios
  - id: bar-1
    category: chocolate bar
    position: [0.0, 0.60, 0.31]
    rests_on: box-1
    brand: kit kat
  - id: note-1
    category: sticky note
    position: [0.0, 0.60, 0.32]
    rests_on: bar-1
    text: "DON'T"
  - id: pack-1
    category: pack
    position: [0.20, 0.25, 0.03]
    brand: oreo
    state: opened
  - id: bottle-2
    category: bottle
    position: [0.32, 0.35, 0.12]
    brand: evian
  - id: tub-1
    category: tub
    position: [0.45, 0.25, 0.04]
    brand: tupperware
    contents: leftover pasta
