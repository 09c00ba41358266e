name: g4b-art-studio
batch: "grounding-r4b"
description: >
  An art studio table. There are two paintbrushes, a small one and a large one,
  a jar of murky rinse water, tubes of red and blue acrylic paint, a tube of
  white oil paint, a wooden palette, a Staedtler pencil, an eraser, an X-Acto
  craft knife, a Moleskine sketchbook, a can of Krylon fixative spray, a rag,
  and a mug of cold coffee.
requests:
  - text: "Pass me some paint."
    kind: category
    targets: [tube-1, tube-2, tube-3]
  - text: "Where's the X-Acto?"
    kind: brand
    targets: [knife-1]
  - text: "The bigger of the two brushes, please."
    kind: property
    targets: [brush-2]
  - text: "My fingers are covered in paint."
    kind: need
    targets: [rag-1]
    why: "The rag is for wiping; the rinse water is already murky."
  - text: "I need to sharpen this pencil. What've we got?"
    kind: use
    targets: [knife-1]
    why: "There is no sharpener; a craft knife can whittle a pencil point."
  - text: "A paint that isn't acrylic."
    kind: negation
    targets: [tube-3]
  - text: "I've been rinsing brushes in that jar all afternoon and it's filthy. Bring it here."
    kind: reference
    targets: [jar-1]
  - text: "A warm colour, acrylic only."
    kind: combined
    targets: [tube-1]
    why: "Red is the warm colour; blue is cool and the white is oil."
objects:
  - id: brush-1
    category: paintbrush
    size: 1
    position: [-0.30, 0.15, 0.01]
  - id: brush-2
    category: paintbrush
    size: 2
    position: [-0.25, 0.18, 0.01]
  - id: jar-1
    category: jar
    contents: water
    state: murky
    position: [-0.45, 0.40, 0.07]
  - id: tube-1
    category: paint tube
    color: red
    kind: acrylic
    position: [0.00, 0.30, 0.01]
  - id: tube-2
    category: paint tube
    color: blue
    kind: acrylic
    position: [0.05, 0.32, 0.01]
  - id: tube-3
    category: paint tube
    color: white
    kind: oil
    position: [0.10, 0.34, 0.01]
  - id: palette-1
    category: palette
    material: wood
    position: [0.20, 0.15, 0.01]
  - id: pencil-1
    category: pencil
    brand: staedtler
    position: [-0.10, 0.10, 0.01]
  - id: eraser-1
    category: eraser
    position: [-0.05, 0.12, 0.01]
  - id: knife-1
    category: craft knife
    brand: x-acto
    position: [0.35, 0.10, 0.01]
  - id: sketchbook-1
    category: sketchbook
    brand: moleskine
    position: [0.00, 0.55, 0.01]
  - id: can-1
    category: can
    contents: fixative spray
    brand: krylon
    position: [0.45, 0.55, 0.10]
  - id: rag-1
    category: rag
    position: [-0.20, 0.50, 0.01]
  - id: mug-1
    category: mug
    contents: coffee
    state: cold
    position: [0.50, 0.30, 0.05]
