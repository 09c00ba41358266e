name: g4a-office-desk
batch: "grounding-r4a"
description: >
  An office desk with a black Sharpie, a blue Bic ballpoint pen, a yellow
  highlighter, a pad of sticky notes, a stapler, a pair of scissors, a mug of
  green tea that has gone cold, a bottle of Advil, a half-eaten granola bar, a
  phone charger and a laptop.
requests:
  - text: my head is absolutely pounding
    kind: need
    targets: [bottle-1]
  - text: I want to mark the important lines on this printout so they jump out at me
    kind: use
    targets: [highlighter-1, marker-1]
    why: a highlighter is made for it; a bold Sharpie would also make lines stand out, a ballpoint would not really
  - text: something to write with that isn't the Sharpie, it bleeds through
    kind: negation
    targets: [pen-1]
    why: the ballpoint is the only other thing to write a note with; a highlighter is not for writing
  - text: where'd my Advil go... oh, there. Hand it over?
    kind: brand
    targets: [bottle-1]
  - text: the tea I made this morning went cold, could you bring it so I can microwave it
    kind: reference
    targets: [mug-1]
  - text: anything sharp on the desk?
    kind: property
    targets: [scissors-1]
  - text: pass me some stationery, whatever's there
    kind: category
    targets: [marker-1, pen-1, highlighter-1, sticky-1, stapler-1, scissors-1]
    why: pens, markers, sticky notes, staplers and scissors all count as stationery or office supplies
  - text: I'm peckish, got a snack nobody's started on yet?
    kind: combined
    targets: []
    why: the only snack is the granola bar, and it is half-eaten
objects:
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.40, 0.20, 0.01]
  - id: pen-1
    category: pen
    kind: ballpoint
    brand: bic
    color: blue
    position: [-0.33, 0.18, 0.01]
  - id: highlighter-1
    category: highlighter
    color: yellow
    position: [-0.26, 0.22, 0.01]
  - id: sticky-1
    category: sticky note pad
    position: [-0.15, 0.30, 0.01]
  - id: stapler-1
    category: stapler
    position: [0.30, 0.35, 0.03]
  - id: scissors-1
    category: scissors
    position: [0.22, 0.15, 0.01]
  - id: mug-1
    category: mug
    contents: green tea
    state: cold
    position: [0.45, 0.20, 0.05]
  - id: bottle-1
    category: pill bottle
    brand: advil
    contents: ibuprofen
    position: [0.40, 0.45, 0.05]
  - id: bar-1
    category: granola bar
    state: half-eaten
    position: [0.10, 0.10, 0.01]
  - id: charger-1
    category: phone charger
    position: [0.05, 0.55, 0.01]
  - id: laptop-1
    category: laptop
    position: [0.00, 0.40, 0.01]
