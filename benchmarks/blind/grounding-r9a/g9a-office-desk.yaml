name: g9a-office-desk
batch: "grounding-r9a"
description: >
  An office desk holds a black Sharpie, a blue Bic pen, a red Bic pen, a yellow
  highlighter, a pad of sticky notes, a stapler, a pair of scissors, a can of
  Red Bull, a bottle of water, and a ceramic mug with tea in it.
requests:
  - text: pass me the Sharpie
    kind: brand
    targets: [marker-1]
  - text: I need to jot down a phone number real quick
    kind: need
    targets: [marker-1, pen-1, pen-2]
  - text: the red pen, not the Sharpie
    kind: combined
    targets: [pen-2]
  - text: anything to drink that's not an energy drink
    kind: negation
    targets: [bottle-1, mug-1]
  - text: something to cut this printout in half
    kind: use
    targets: [scissors-1]
  - text: something with a bit of a kick to keep me awake
    kind: property
    targets: [can-1, mug-1]
    why: the Red Bull and the tea both have caffeine
  - text: either the highlighter or a sticky note
    kind: alternative
    targets: [highlighter-1, notes-1]
objects:
  - {id: marker-1, category: marker, brand: sharpie, color: black, position: [-0.35, 0.20, 0.01]}
  - {id: pen-1, category: pen, brand: bic, color: blue, position: [-0.30, 0.15, 0.01]}
  - {id: pen-2, category: pen, brand: bic, color: red, position: [-0.25, 0.18, 0.01]}
  - {id: highlighter-1, category: highlighter, color: yellow, position: [-0.20, 0.25, 0.01]}
  - {id: notes-1, category: sticky notes, position: [-0.05, 0.20, 0.01]}
  - {id: stapler-1, category: stapler, position: [0.10, 0.35, 0.03]}
  - {id: scissors-1, category: scissors, position: [0.20, 0.15, 0.01]}
  - {id: can-1, category: energy drink, brand: red bull, position: [0.35, 0.40, 0.06]}
  - {id: bottle-1, category: bottle, contents: water, position: [0.45, 0.35, 0.10]}
  - {id: mug-1, category: mug, contents: tea, material: ceramic, position: [0.30, 0.25, 0.05]}
