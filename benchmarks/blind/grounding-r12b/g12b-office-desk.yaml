name: g12b-office-desk
batch: "grounding-r12b"
description: >
  An office desk with a laptop in the middle. To its left are a black Sharpie,
  a blue Bic ballpoint pen, a yellow highlighter and a pad of sticky notes. To
  its right are a stapler, a pair of scissors, a roll of Scotch tape, a ceramic
  mug of green tea, a bottle of Advil, and a granola bar with a bite or two
  taken out of it.
requests:
  - text: ugh, my head is pounding
    kind: need
    targets: [bottle-1]
  - text: I want to clip this article out of the magazine, what can I use?
    kind: use
    targets: [scissors-1]
  - text: hand me a writing utensil
    kind: category
    targets: [marker-1, pen-1, highlighter-1]
  - text: where's my Sharpie? toss it over
    kind: brand
    targets: [marker-1]
  - text: something to write with, but not the highlighter
    kind: negation
    targets: [marker-1, pen-1]
  - text: is there a black marker that isn't a Sharpie?
    kind: combined
    targets: []
    why: the only black marker is the Sharpie
  - text: I only got a couple of bites into that snack, can I have it back?
    kind: reference
    targets: [granola-1]
  - text: anything on here with caffeine in it?
    kind: property
    targets: [mug-1]
    why: green tea has caffeine; nothing else on the desk does
objects:
  - {id: laptop-1, category: laptop, position: [0.0, 0.40, 0.01]}
  - {id: marker-1, category: marker, brand: sharpie, color: black, position: [-0.45, 0.20, 0.01]}
  - {id: pen-1, category: pen, brand: bic, color: blue, type: ballpoint, position: [-0.40, 0.22, 0.01]}
  - {id: highlighter-1, category: highlighter, color: yellow, position: [-0.35, 0.19, 0.01]}
  - {id: sticky-1, category: sticky notes, position: [-0.50, 0.38, 0.01]}
  - {id: stapler-1, category: stapler, position: [0.35, 0.45, 0.03]}
  - {id: scissors-1, category: scissors, position: [0.30, 0.20, 0.01]}
  - {id: tape-1, category: tape, brand: scotch, position: [0.45, 0.30, 0.02]}
  - {id: mug-1, category: mug, contents: green tea, material: ceramic, position: [0.55, 0.40, 0.05]}
  - {id: bottle-1, category: pill bottle, brand: advil, contents: ibuprofen, position: [0.50, 0.18, 0.04]}
  - {id: granola-1, category: granola bar, state: half-eaten, position: [0.38, 0.12, 0.01]}
