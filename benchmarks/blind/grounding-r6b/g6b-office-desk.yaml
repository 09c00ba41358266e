name: g6b-office-desk
batch: "grounding-r6b"
description: >
  An office desk holds a red Swingline stapler, a small box of paper clips, a
  black Sharpie, a blue Bic ballpoint pen, a red Pilot G2 gel pen, a pad of
  yellow Post-it notes, a roll of Scotch tape, a pair of scissors, a mug of
  lukewarm tea, a bottle of Dasani water and a tin of Altoids.
requests:
  - text: "Is that tin full of mints? Toss it here."
    kind: reference
    targets: [tin-1]
  - text: "What've you got that'll keep these pages together?"
    kind: use
    targets: [stapler-1, box-1]
    why: A stapler or paper clips hold pages together.
  - text: "Give me either the Sharpie or one of the pens."
    kind: alternative
    targets: [marker-1, pen-1, pen-2]
  - text: "Can I borrow a pen? Not the Bic, it keeps skipping."
    kind: negation
    targets: [pen-2]
    why: The only pen that is not the Bic is the Pilot gel pen; the Sharpie is a marker.
  - text: "Ugh, my breath still smells of that garlic bread from lunch."
    kind: need
    targets: [tin-1]
  - text: "Something sticky I can scribble a reminder on."
    kind: combined
    targets: [notes-1]
    why: Tape is sticky but not for writing notes on.
  - text: "Where's my Dasani?"
    kind: brand
    targets: [bottle-1]
  - text: "Is there a drink on here somewhere?"
    kind: category
    targets: [mug-1, bottle-1]
objects:
  - id: stapler-1
    category: stapler
    brand: swingline
    color: red
    position: [-0.40, 0.30, 0.04]
  - id: box-1
    category: box
    contents: paper clips
    position: [-0.30, 0.15, 0.01]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.15, 0.10, 0.01]
  - id: pen-1
    category: pen
    brand: bic
    kind: ballpoint
    color: blue
    position: [-0.10, 0.12, 0.01]
  - id: pen-2
    category: pen
    brand: pilot
    product: g2
    kind: gel
    color: red
    position: [-0.05, 0.14, 0.01]
  - id: notes-1
    category: sticky note pad
    brand: post-it
    color: yellow
    position: [0.05, 0.20, 0.01]
  - id: tape-1
    category: tape roll
    brand: scotch
    position: [0.15, 0.35, 0.03]
  - id: scissors-1
    category: scissors
    position: [0.20, 0.12, 0.01]
  - id: mug-1
    category: mug
    contents: tea
    state: lukewarm
    position: [0.35, 0.25, 0.05]
  - id: bottle-1
    category: bottle
    brand: dasani
    contents: water
    position: [0.45, 0.40, 0.10]
  - id: tin-1
    category: tin
    brand: altoids
    contents: mints
    position: [0.28, 0.05, 0.01]
