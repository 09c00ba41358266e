name: r11a-brands-garage
batch: "reading-r11a"
style: "brands"
description: >
  Garage workbench. There's a can of WD-40 on the left, then a roll of silver Duck tape
  and my old Stanley knife. Two drills: the yellow DeWalt with its battery in, and the
  Makita next to it. A bottle of Gorilla Glue at the back, and an unopened pack of
  Duracell AAs.
requests:
  - text: "the WD-40"
    targets: [can-1]
  - text: "a drill"
    targets: [drill-1, drill-2]
  - text: "the Makita"
    targets: [drill-2]
  - text: "the yellow drill"
    targets: [drill-1]
  - text: "the glue"
    targets: [bottle-1]
  - text: "some batteries"
    targets: [pack-1]
  - text: "the Stanley knife"
    targets: [knife-1]
objects:
  - id: can-1
    category: can
    position: [-0.5, 0.4, 0.1]
    brand: wd-40
  - id: tape-1
    category: tape
    position: [-0.3, 0.35, 0.025]
    brand: duck
    color: silver
  - id: knife-1
    category: utility knife
    position: [-0.15, 0.2, 0.01]
    brand: stanley
    age: old
  - id: drill-1
    category: drill
    position: [0.1, 0.35, 0.1]
    brand: dewalt
    color: yellow
  - id: drill-2
    category: drill
    position: [0.32, 0.35, 0.1]
    brand: makita
  - id: bottle-1
    category: bottle
    position: [0.0, 0.7, 0.07]
    brand: gorilla
    contents: glue
  - id: pack-1
    category: pack
    position: [0.45, 0.15, 0.01]
    brand: duracell
    contents: aa batteries
    state: unopened
