name: g8b-office-desk
batch: "grounding-r8b"
description: >
  An office desk with a blue Bic pen the user has just signed a form with, a
  red pen, a black Sharpie, a pad of yellow sticky notes, a stapler, a pair of
  scissors, a mug of tea that has gone cold, a bottle of Evian water, a phone
  lying next to its charger, a Nature Valley granola bar and a tape dispenser.
requests:
  - text: "Quick, I need to jot down a phone number before I forget it."
    kind: need
    targets: [pen-1, pen-2, marker-1, pad-1]
    why: Any of the pens or the Sharpie to write with, or the sticky notes to write on.
  - text: "Toss me the Sharpie."
    kind: brand
    targets: [marker-1]
  - text: "Any pen except the Bic."
    kind: negation
    targets: [pen-2]
    why: The Sharpie is a marker, not a pen; the red pen is the only other pen.
  - text: "I need something to keep these pages together."
    kind: use
    targets: [stapler-1, tape-1]
  - text: "Give me back the pen I just signed with."
    kind: reference
    targets: [pen-1]
  - text: "Is there anything to snack on?"
    kind: category
    targets: [bar-1]
  - text: "The red pen or the marker, doesn't matter."
    kind: alternative
    targets: [pen-2, marker-1]
  - text: "I'd love something hot to drink."
    kind: property
    targets: []
    why: The tea has gone cold and nothing else hot is there.
objects:
  - id: pen-1
    category: pen
    brand: bic
    color: blue
    position: [-0.10, 0.12, 0.01]
  - id: pen-2
    category: pen
    color: red
    position: [-0.05, 0.15, 0.01]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [0.02, 0.18, 0.01]
  - id: pad-1
    category: sticky note pad
    color: yellow
    position: [-0.20, 0.20, 0.01]
  - id: stapler-1
    category: stapler
    position: [0.30, 0.40, 0.03]
  - id: scissors-1
    category: scissors
    position: [0.22, 0.30, 0.01]
  - id: mug-1
    category: mug
    contents: tea
    state: cold
    position: [-0.40, 0.35, 0.05]
  - id: bottle-1
    category: bottle
    brand: evian
    contents: water
    position: [-0.48, 0.45, 0.12]
  - id: phone-1
    category: phone
    position: [0.45, 0.15, 0.01]
  - id: charger-1
    category: charger
    position: [0.52, 0.20, 0.01]
  - id: bar-1
    category: granola bar
    brand: nature valley
    position: [0.10, 0.45, 0.01]
  - id: tape-1
    category: tape dispenser
    position: [0.38, 0.45, 0.04]
