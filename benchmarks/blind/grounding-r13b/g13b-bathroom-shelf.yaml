name: g13b-bathroom-shelf
batch: "grounding-r13b"
description: >
  On the bathroom shelf there is a tube of Colgate toothpaste, a blue
  toothbrush, a green toothbrush, a bottle of Listerine mouthwash, a can of
  Gillette shaving foam, a disposable razor, a stick of Old Spice deodorant,
  a bottle of Advil, a jar of cotton balls, and a hairbrush.
requests:
  - text: "My head is absolutely pounding."
    kind: need
    targets: [bottle-2]
  - text: "Is the Old Spice up there? Grab it for me."
    kind: brand
    targets: [deodorant-1]
  - text: "Hand me my toothbrush. Not the blue one, that's my brother's."
    kind: negation
    targets: [toothbrush-2]
  - text: "Anything minty?"
    kind: property
    targets: [tube-1, bottle-1]
    why: "Toothpaste and mouthwash are both minty."
  - text: "Is there any medicine on the shelf?"
    kind: category
    targets: [bottle-2]
  - text: "Floss or mouthwash, whichever's there."
    kind: alternative
    targets: [bottle-1]
  - text: "The shaving stuff, but not the blade."
    kind: combined
    targets: [can-1]
  - text: "Something to get the knots out of my hair."
    kind: use
    targets: [hairbrush-1]
objects:
  - id: tube-1
    category: toothpaste
    brand: colgate
    position: [-0.40, 0.10, 0.02]
  - id: toothbrush-1
    category: toothbrush
    color: blue
    position: [-0.30, 0.08, 0.01]
  - id: toothbrush-2
    category: toothbrush
    color: green
    position: [-0.25, 0.08, 0.01]
  - id: bottle-1
    category: bottle
    brand: listerine
    contents: mouthwash
    position: [-0.12, 0.12, 0.11]
  - id: can-1
    category: shaving foam
    brand: gillette
    position: [0.00, 0.10, 0.09]
  - id: razor-1
    category: razor
    kind: disposable
    position: [0.10, 0.07, 0.01]
  - id: deodorant-1
    category: deodorant
    brand: old spice
    position: [0.20, 0.10, 0.06]
  - id: bottle-2
    category: pill bottle
    brand: advil
    contents: ibuprofen
    position: [0.30, 0.10, 0.05]
  - id: jar-1
    category: jar
    contents: cotton balls
    position: [0.40, 0.12, 0.06]
  - id: hairbrush-1
    category: hairbrush
    position: [0.50, 0.08, 0.02]
