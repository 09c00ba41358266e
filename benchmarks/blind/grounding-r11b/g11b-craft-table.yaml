name: g11b-craft-table
batch: "grounding-r11b"
description: >
  A craft table covered in supplies: orange-handled pinking shears, a small
  pair of green safety scissors, an Elmer's glue stick, a hot glue gun that is
  plugged in and hot, a stack of construction paper, a box of Crayola crayons,
  a jar of dirty paint water with a paintbrush standing in it, a tube of red
  acrylic paint, a roll of floral washi tape, a little jar of gold glitter, and
  a metal ruler.
requests:
  - text: "How do I stick these two sheets together?"
    kind: use
    targets: [gluestick-1, gun-1, tape-1]
  - text: "Is anything on here hot? The kids are about to sit down."
    kind: property
    targets: [gun-1]
  - text: "Scissors that are safe for a six-year-old."
    kind: combined
    targets: [scissors-1]
  - text: "Can you get the Crayolas out for her?"
    kind: brand
    targets: [box-1]
  - text: "That jar with the brush in it needs dumping, can I have it?"
    kind: reference
    targets: [jar-1]
  - text: "Could you pass the scissors?"
    kind: category
    targets: [shears-1, scissors-1]
    why: "Pinking shears are a kind of scissors."
  - text: "I need to draw a perfectly straight line across this card."
    kind: need
    targets: [ruler-1]
  - text: "The glitter or the red paint, either's fine."
    kind: alternative
    targets: [jar-2, tube-1]
objects:
  - id: shears-1
    category: pinking shears
    color: orange
    position: [-0.45, 0.20, 0.01]
  - id: scissors-1
    category: scissors
    kind: safety
    color: green
    size: 1
    position: [-0.35, 0.15, 0.01]
  - id: gluestick-1
    category: glue stick
    brand: "elmer's"
    position: [-0.20, 0.25, 0.02]
  - id: gun-1
    category: hot glue gun
    state: hot
    position: [0.45, 0.50, 0.06]
  - id: paper-1
    category: construction paper
    position: [0.00, 0.40, 0.01]
  - id: box-1
    category: box
    brand: "crayola"
    contents: crayons
    position: [0.20, 0.20, 0.02]
  - id: jar-1
    category: jar
    contents: water
    state: dirty
    position: [0.30, 0.40, 0.06]
  - id: brush-1
    category: paintbrush
    position: [0.30, 0.40, 0.10]
    in: jar-1
  - id: tube-1
    category: tube
    contents: acrylic paint
    color: red
    position: [0.10, 0.15, 0.01]
  - id: tape-1
    category: washi tape
    pattern: floral
    position: [-0.10, 0.15, 0.02]
  - id: jar-2
    category: jar
    contents: glitter
    color: gold
    position: [0.38, 0.22, 0.03]
  - id: ruler-1
    category: ruler
    material: metal
    position: [-0.15, 0.50, 0.00]
