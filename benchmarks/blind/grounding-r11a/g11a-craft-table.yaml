name: g11a-craft-table
batch: "grounding-r11a"
description: >
  A craft table covered in supplies: a bottle of Elmer's glue, a glue stick,
  a pair of pinking shears with zigzag blades, a pair of safety scissors, a
  box of Crayola crayons, a set of watercolor paints, a jar of dirty water
  with two paintbrushes standing in it (one big, one small), a roll of washi
  tape, a pad of construction paper, a bag of googly eyes, and a hot glue gun
  that is plugged in and heated up.
requests:
  - text: "I need to stick these feathers onto the card."
    kind: use
    targets: [bottle-1, glue-stick-1, glue-gun-1, tape-1]
    why: Any of the glues works, and washi tape would hold a feather too.
  - text: "Either the crayons or the paints. She just wants to color."
    kind: alternative
    targets: [box-1, paints-1]
  - text: "Scissors, but not the zigzag ones."
    kind: negation
    targets: [scissors-2]
  - text: "Hand me whatever's hot so I can unplug it."
    kind: property
    targets: [glue-gun-1]
  - text: "The big one sitting in the water, I need it."
    kind: reference
    targets: [brush-1]
  - text: "Could you pass me some paper?"
    kind: category
    targets: [paper-1]
  - text: "A glue my five-year-old can use by herself, so not the hot one."
    kind: combined
    targets: [bottle-1, glue-stick-1]
  - text: "Pass the Crayola box over here."
    kind: brand
    targets: [box-1]
objects:
  - id: bottle-1
    category: bottle
    brand: "elmer's"
    contents: "glue"
    position: [-0.45, 0.40, 0.07]
  - id: glue-stick-1
    category: glue stick
    position: [-0.35, 0.30, 0.02]
  - id: scissors-1
    category: scissors
    kind: "pinking shears"
    position: [-0.25, 0.20, 0.01]
  - id: scissors-2
    category: scissors
    kind: "safety scissors"
    position: [-0.15, 0.18, 0.01]
  - id: box-1
    category: box
    brand: "crayola"
    contents: "crayons"
    position: [0.00, 0.45, 0.02]
  - id: paints-1
    category: paint set
    kind: "watercolor"
    position: [0.15, 0.40, 0.02]
  - id: jar-1
    category: jar
    contents: "dirty water"
    position: [0.30, 0.50, 0.06]
  - id: brush-1
    category: paintbrush
    size: 2
    in: jar-1
    position: [0.29, 0.50, 0.14]
  - id: brush-2
    category: paintbrush
    size: 1
    in: jar-1
    position: [0.31, 0.50, 0.12]
  - id: tape-1
    category: washi tape
    position: [0.40, 0.25, 0.02]
  - id: paper-1
    category: construction paper pad
    position: [-0.10, 0.55, 0.01]
  - id: bag-1
    category: bag
    contents: "googly eyes"
    position: [0.50, 0.40, 0.02]
  - id: glue-gun-1
    category: hot glue gun
    state: "hot"
    position: [0.50, 0.60, 0.05]
