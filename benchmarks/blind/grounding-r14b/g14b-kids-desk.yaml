name: g14b-kids-desk
batch: "grounding-r14b"
description: >
  A kid's desk with a pencil case that has a pencil with a broken tip inside
  it, a sharpened pencil lying beside the case, a pencil sharpener, a pink
  eraser, a ruler, a box of Crayola markers, a Capri Sun juice pouch, a bag of
  Goldfish crackers, a math workbook, and a glue stick.
requests:
  - text: "Oops, I wrote the wrong answer."
    kind: need
    targets: [eraser-1]
  - text: "What do I use to make my lines straight?"
    kind: use
    targets: [ruler-1]
  - text: "Can I have my Capri Sun?"
    kind: brand
    targets: [pouch-1]
  - text: "Give me a pencil that isn't broken."
    kind: negation
    targets: [pencil-1]
  - text: "Give me back the pencil I left in my pencil case."
    kind: reference
    targets: [pencil-2]
  - text: "Can I have a snack?"
    kind: category
    targets: [bag-1]
  - text: "I want something sweet."
    kind: property
    targets: [pouch-1]
    why: "Juice is sweet; Goldfish crackers are savory."
  - text: "Hand me a pencil or a marker."
    kind: alternative
    targets: [pencil-1, pencil-2, box-1]
objects:
  - id: pencil-case-1
    category: pencil case
    position: [-0.35, 0.40, 0.03]
  - id: pencil-2
    category: pencil
    state: broken tip
    in: pencil-case-1
    position: [-0.35, 0.40, 0.03]
  - id: pencil-1
    category: pencil
    state: sharpened
    position: [-0.22, 0.38, 0.01]
  - id: sharpener-1
    category: pencil sharpener
    position: [-0.15, 0.25, 0.02]
  - id: eraser-1
    category: eraser
    color: pink
    position: [-0.05, 0.20, 0.01]
  - id: ruler-1
    category: ruler
    position: [0.00, 0.50, 0.01]
  - id: box-1
    category: box
    brand: crayola
    contents: markers
    position: [0.15, 0.45, 0.02]
  - id: pouch-1
    category: juice pouch
    brand: capri sun
    contents: juice
    position: [0.35, 0.30, 0.06]
  - id: bag-1
    category: bag
    brand: goldfish
    contents: crackers
    position: [0.45, 0.40, 0.05]
  - id: workbook-1
    category: workbook
    subject: math
    position: [0.05, 0.25, 0.01]
  - id: glue-stick-1
    category: glue stick
    position: [0.25, 0.18, 0.02]
