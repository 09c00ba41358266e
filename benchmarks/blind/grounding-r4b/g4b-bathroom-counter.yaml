name: g4b-bathroom-counter
batch: "grounding-r4b"
description: >
  A bathroom counter. There is a blue Oral-B electric toothbrush, a plain pink
  manual toothbrush, a tube of Colgate toothpaste, a container of dental floss,
  a bottle of Listerine mouthwash, a Gillette razor, a can of shaving cream, a
  pump bottle of hand soap, a bottle of Advil, a hairbrush, a plastic cup of
  water, a pair of tweezers, and a jar of cotton balls.
requests:
  - text: "Where's my Advil got to?"
    kind: brand
    targets: [bottle-3]
  - text: "Ow, I've got a splinter in my thumb."
    kind: need
    targets: [tweezers-1]
  - text: "I just used that blue toothbrush and it needs a rinse. Give it here."
    kind: reference
    targets: [toothbrush-1]
  - text: "Is there anything minty?"
    kind: property
    targets: [toothpaste-1, bottle-1]
    why: "Toothpaste and mouthwash are the mint-flavoured things."
  - text: "Something to get the knots out of my hair, please."
    kind: use
    targets: [brush-1]
  - text: "Either the floss or the mouthwash, I'm not fussy."
    kind: alternative
    targets: [floss-1, bottle-1]
  - text: "Do we have any headache tablets other than the Advil?"
    kind: combined
    targets: []
    why: "Advil is the only medicine on the counter."
objects:
  - id: toothbrush-1
    category: toothbrush
    brand: oral-b
    kind: electric
    color: blue
    position: [-0.35, 0.20, 0.10]
  - id: toothbrush-2
    category: toothbrush
    kind: manual
    color: pink
    position: [-0.28, 0.22, 0.01]
  - id: toothpaste-1
    category: toothpaste
    brand: colgate
    position: [-0.20, 0.15, 0.02]
  - id: floss-1
    category: dental floss
    position: [-0.10, 0.25, 0.02]
  - id: bottle-1
    category: bottle
    contents: mouthwash
    brand: listerine
    position: [0.00, 0.40, 0.12]
  - id: razor-1
    category: razor
    brand: gillette
    position: [0.15, 0.15, 0.01]
  - id: can-1
    category: can
    contents: shaving cream
    position: [0.22, 0.35, 0.09]
  - id: bottle-2
    category: pump bottle
    contents: hand soap
    position: [0.45, 0.45, 0.09]
  - id: bottle-3
    category: bottle
    contents: ibuprofen
    brand: advil
    position: [0.35, 0.30, 0.05]
  - id: brush-1
    category: hairbrush
    position: [0.40, 0.12, 0.02]
  - id: cup-1
    category: cup
    contents: water
    material: plastic
    position: [-0.45, 0.40, 0.05]
  - id: tweezers-1
    category: tweezers
    position: [0.05, 0.10, 0.01]
  - id: jar-1
    category: jar
    contents: cotton balls
    position: [-0.15, 0.45, 0.06]
