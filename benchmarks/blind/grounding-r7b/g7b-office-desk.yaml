name: g7b-office-desk
batch: "grounding-r7b"
description: >
  An office desk. A Dell laptop sits in the middle with its charger beside it.
  To the left are a blue Bic pen, a red gel pen, a black Sharpie, a yellow pad
  of Post-it notes and a stapler. On the right are a pair of scissors, a Scotch
  tape dispenser, a mug of tea that has gone cold, a bottle of water and a
  Nature Valley granola bar.
requests:
  - text: "Pass me the Sharpie, please."
    kind: brand
    targets: [marker-1]
  - text: "Quick, I have to jot down this phone number before I forget it."
    kind: need
    targets: [pen-1, pen-2, marker-1]
    why: "Any of the writing tools works; the Post-it pad is something to write on, not with."
  - text: "Got anything to keep these pages together?"
    kind: use
    targets: [stapler-1, tape-1]
  - text: "Any pen other than the Bic."
    kind: negation
    targets: [pen-2]
    why: "The Sharpie is a marker, not a pen."
  - text: "A highlighter or a pencil, whichever you can find."
    kind: alternative
    targets: []
    why: "There is no highlighter and no pencil on the desk."
  - text: "Hand me something with a sharp edge."
    kind: property
    targets: [scissors-1]
  - text: "Is there a snack anywhere on this desk?"
    kind: category
    targets: [bar-1]
  - text: "Something cold to drink that isn't plain water."
    kind: combined
    targets: [mug-1]
    why: "The tea has gone cold; the only other drink is the water."
objects:
  - id: laptop-1
    category: laptop
    brand: dell
    position: [0.00, 0.40, 0.01]
  - id: charger-1
    category: charger
    position: [0.22, 0.45, 0.02]
  - id: pen-1
    category: pen
    brand: bic
    color: blue
    position: [-0.45, 0.20, 0.01]
  - id: pen-2
    category: pen
    type: gel pen
    color: red
    position: [-0.40, 0.22, 0.01]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.35, 0.18, 0.01]
  - id: notepad-1
    category: notepad
    brand: post-it
    color: yellow
    position: [-0.50, 0.35, 0.01]
  - id: stapler-1
    category: stapler
    position: [-0.40, 0.45, 0.03]
  - id: scissors-1
    category: scissors
    position: [0.35, 0.18, 0.01]
  - id: tape-1
    category: tape dispenser
    brand: scotch
    position: [0.45, 0.25, 0.04]
  - id: mug-1
    category: mug
    contents: tea
    state: cold
    position: [0.40, 0.40, 0.05]
  - id: bottle-1
    category: bottle
    contents: water
    position: [0.52, 0.45, 0.11]
  - id: bar-1
    category: granola bar
    brand: nature valley
    position: [0.30, 0.30, 0.01]
