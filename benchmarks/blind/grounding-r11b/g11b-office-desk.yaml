name: g11b-office-desk
batch: "grounding-r11b"
description: >
  An office desk with a blue Bic pen, a red pen with no brand on it, a black
  Sharpie marker, a yellow highlighter, a black stapler, a pad of yellow
  Post-it notes, a pair of scissors, a mug of tea that has gone cold, a bottle
  of Evian water, a Clif bar, and a tape dispenser.
requests:
  - text: "Do you have a pen I could borrow?"
    kind: category
    targets: [pen-1, pen-2]
    why: "The Sharpie is a marker and the highlighter is not a pen."
  - text: "Toss me the Sharpie."
    kind: brand
    targets: [marker-1]
  - text: "That tea has gone stone cold. Could you get it off my desk?"
    kind: reference
    targets: [mug-1]
  - text: "These handouts keep coming apart and I need the pages to stay together."
    kind: need
    targets: [stapler-1, tape-1]
    why: "A staple or a strip of tape would both hold the pages."
  - text: "Could I get the Clif bar or the Evian? Either's fine."
    kind: alternative
    targets: [bar-1, bottle-1]
  - text: "A pen, please, but not the Bic, it keeps skipping."
    kind: negation
    targets: [pen-2]
  - text: "Something yellow I can jot a reminder on."
    kind: combined
    targets: [notepad-1]
    why: "The highlighter is yellow too, but you write with it, not on it."
  - text: "What can I use to cut this coupon out?"
    kind: use
    targets: [scissors-1]
objects:
  - id: pen-1
    category: pen
    brand: "bic"
    color: blue
    position: [-0.30, 0.20, 0.01]
  - id: pen-2
    category: pen
    color: red
    position: [-0.25, 0.22, 0.01]
  - id: marker-1
    category: marker
    brand: "sharpie"
    color: black
    position: [-0.20, 0.18, 0.01]
  - id: highlighter-1
    category: highlighter
    color: yellow
    position: [-0.14, 0.20, 0.01]
  - id: stapler-1
    category: stapler
    color: black
    position: [0.30, 0.35, 0.03]
  - id: notepad-1
    category: sticky note pad
    brand: "post-it"
    color: yellow
    position: [0.00, 0.15, 0.01]
  - id: scissors-1
    category: scissors
    position: [0.15, 0.25, 0.01]
  - id: mug-1
    category: mug
    contents: tea
    state: cold
    position: [0.40, 0.15, 0.05]
  - id: bottle-1
    category: bottle
    brand: "evian"
    contents: water
    position: [0.45, 0.45, 0.11]
  - id: bar-1
    category: granola bar
    brand: "clif"
    position: [-0.40, 0.40, 0.01]
  - id: tape-1
    category: tape dispenser
    position: [0.20, 0.45, 0.03]
