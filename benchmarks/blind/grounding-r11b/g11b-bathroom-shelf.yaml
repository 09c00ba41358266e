name: g11b-bathroom-shelf
batch: "grounding-r11b"
description: >
  A bathroom shelf holding a tube of Colgate toothpaste, a blue toothbrush, a
  green toothbrush still in its packaging, Oral-B dental floss, a Gillette
  razor, a can of Barbasol shaving cream, a bottle of Listerine mouthwash, a
  bottle of Head & Shoulders shampoo, a glass jar of cotton balls, a bottle of
  Advil, an Old Spice deodorant stick, and a pump bottle of Nivea hand lotion.
requests:
  - text: "My head is absolutely pounding."
    kind: need
    targets: [bottle-3]
  - text: "Where did the Listerine end up? Could you grab it?"
    kind: brand
    targets: [bottle-1]
  - text: "I've got a bit of spinach stuck between my teeth, what can I get it out with?"
    kind: use
    targets: [floss-1, toothbrush-1, toothbrush-2]
    why: "Floss is best, but either toothbrush would also do."
  - text: "A toothbrush, but not the one that's already been used."
    kind: negation
    targets: [toothbrush-2]
    why: "The green one is still in its packaging."
  - text: "Anything minty up there?"
    kind: property
    targets: [toothpaste-1, bottle-1]
    why: "Colgate and Listerine are mint; the floss's flavour is not given."
  - text: "Is there any kind of medicine on the shelf?"
    kind: category
    targets: [bottle-3]
  - text: "One of the bottles, but nothing you'd put in your mouth."
    kind: combined
    targets: [bottle-2, bottle-4]
    why: "Listerine is swished and Advil is swallowed; shampoo and lotion are not."
  - text: "The Old Spice or the Barbasol, I don't mind which."
    kind: alternative
    targets: [deodorant-1, can-1]
objects:
  - id: toothpaste-1
    category: toothpaste
    brand: "colgate"
    position: [-0.40, 0.10, 0.02]
  - id: toothbrush-1
    category: toothbrush
    color: blue
    position: [-0.33, 0.10, 0.01]
  - id: toothbrush-2
    category: toothbrush
    color: green
    state: packaged
    position: [-0.27, 0.10, 0.02]
  - id: floss-1
    category: dental floss
    brand: "oral-b"
    position: [-0.20, 0.08, 0.02]
  - id: razor-1
    category: razor
    brand: "gillette"
    position: [-0.12, 0.08, 0.01]
  - id: can-1
    category: can
    brand: "barbasol"
    contents: shaving cream
    position: [-0.02, 0.12, 0.09]
  - id: bottle-1
    category: bottle
    brand: "listerine"
    contents: mouthwash
    position: [0.08, 0.12, 0.11]
  - id: bottle-2
    category: bottle
    brand: "head & shoulders"
    contents: shampoo
    position: [0.17, 0.12, 0.11]
  - id: jar-1
    category: jar
    contents: cotton balls
    material: glass
    position: [0.26, 0.10, 0.06]
  - id: bottle-3
    category: bottle
    brand: "advil"
    contents: ibuprofen
    position: [0.33, 0.08, 0.05]
  - id: deodorant-1
    category: deodorant
    brand: "old spice"
    position: [0.40, 0.10, 0.06]
  - id: bottle-4
    category: bottle
    brand: "nivea"
    contents: hand lotion
    kind: pump
    position: [0.48, 0.12, 0.09]
