name: g5a-office-desk
batch: "grounding-r5a"
description: >
  An office desk holds a blue Bic ballpoint pen, a black Sharpie marker, a
  yellow highlighter, a stapler, a pair of scissors, a yellow pad of Post-it
  notes, a mug of hot coffee, a half-full bottle of Dasani water, a bottle of
  Advil, and a phone charging cable.
requests:
  - text: "My head's been pounding since lunch."
    kind: need
    targets: [advil-1]
  - text: "Got anything I can fasten these pages together with?"
    kind: use
    targets: [stapler-1]
  - text: "Is there anything warm to drink?"
    kind: property
    targets: [mug-1]
  - text: "Something to write with that isn't the Bic."
    kind: negation
    targets: [marker-1]
    why: The Sharpie writes; a highlighter is for marking over text, not writing, so it is left out.
  - text: "Could you pass me that blue thing I was writing with a minute ago?"
    kind: reference
    targets: [pen-1]
  - text: "Sharpie or highlighter, I just need to mark this box."
    kind: alternative
    targets: [marker-1, highlighter-1]
  - text: "Where'd my Post-its go? Toss 'em over."
    kind: brand
    targets: [notes-1]
  - text: "Is there a highlighter in any colour other than yellow?"
    kind: combined
    targets: []
    why: The only highlighter is yellow.
objects:
  - id: pen-1
    category: pen
    brand: bic
    kind: ballpoint
    color: blue
    position: [-0.30, 0.20, 0.01]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.25, 0.22, 0.01]
  - id: highlighter-1
    category: highlighter
    color: yellow
    position: [-0.20, 0.24, 0.01]
  - id: stapler-1
    category: stapler
    position: [0.10, 0.45, 0.03]
  - id: scissors-1
    category: scissors
    position: [0.00, 0.30, 0.01]
  - id: notes-1
    category: sticky note pad
    brand: post-it
    color: yellow
    position: [-0.10, 0.35, 0.01]
  - id: mug-1
    category: mug
    contents: coffee
    state: hot
    position: [0.35, 0.25, 0.05]
  - id: bottle-1
    category: bottle
    brand: dasani
    contents: water
    state: half full
    position: [0.45, 0.40, 0.10]
  - id: advil-1
    category: pill bottle
    brand: advil
    contents: ibuprofen
    position: [0.25, 0.55, 0.04]
  - id: cable-1
    category: charging cable
    position: [-0.45, 0.60, 0.01]
