name: g7a-office-desk
batch: "grounding-r7a"
description: >
  An office desk. A mesh pen cup holds a blue Bic ballpoint and a red gel pen,
  and a black Sharpie lies beside it. There is also a stapler, a pad of yellow
  Post-it notes, a pair of scissors, an open laptop, a mug of lukewarm tea, a
  small bottle of Advil, a steel water bottle and a USB-C charging cable.
requests:
  - kind: need
    text: my head is absolutely pounding
    targets: [bottle-1]
  - kind: brand
    text: toss me the Post-its
    targets: [notes-1]
  - kind: alternative
    text: a pen or a marker, whichever you can reach
    targets: [pen-1, pen-2, marker-1]
  - kind: use
    text: I need to keep these pages together
    targets: [stapler-1]
  - kind: negation
    text: can I borrow a pen that isn't the Bic?
    targets: [pen-2]
    why: The Sharpie is a marker, so the red gel pen is the only other pen.
  - kind: reference
    text: I left my tea over there a while ago, bring it back?
    targets: [mug-1]
  - kind: combined
    text: the blue one, not the marker
    targets: [pen-1]
  - kind: property
    text: anything here with a sharp edge?
    targets: [scissors-1]
objects:
  - id: cup-1
    category: pen cup
    material: mesh
    position: [-0.40, 0.50, 0.05]
  - id: pen-1
    category: pen
    brand: bic
    kind: ballpoint
    color: blue
    position: [-0.41, 0.50, 0.09]
    in: cup-1
  - id: pen-2
    category: pen
    kind: gel pen
    color: red
    position: [-0.39, 0.51, 0.09]
    in: cup-1
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.30, 0.45, 0.01]
  - id: stapler-1
    category: stapler
    position: [0.45, 0.40, 0.03]
  - id: notes-1
    category: sticky notes
    brand: post-it
    color: yellow
    position: [-0.20, 0.25, 0.01]
  - id: scissors-1
    category: scissors
    position: [0.30, 0.20, 0.01]
  - id: laptop-1
    category: laptop
    state: open
    position: [0.00, 0.45, 0.10]
  - id: mug-1
    category: mug
    contents: tea
    state: lukewarm
    position: [0.35, 0.60, 0.05]
  - id: bottle-1
    category: pill bottle
    brand: advil
    contents: ibuprofen
    position: [0.55, 0.55, 0.04]
  - id: bottle-2
    category: water bottle
    material: steel
    position: [-0.55, 0.30, 0.12]
  - id: cable-1
    category: charging cable
    kind: usb-c
    position: [0.20, 0.65, 0.01]
