name: g9b-office-desk
batch: "grounding-r9b"
description: >
  An office desk. A black Bic ballpoint and a red Pilot gel pen lie on a yellow
  legal pad. A green Sharpie marker sits beside a stapler. There is a pair of
  orange-handled scissors, a roll of Scotch tape, and a ceramic mug of green
  tea that has gone cold. A can of Red Bull stands by the monitor, and a
  granola bar is next to the keyboard. A small bottle of Advil is in the corner.
requests:
  - text: hand me a pen
    kind: category
    targets: [pen-1, pen-2]
  - text: can I borrow your Sharpie for a sec
    kind: brand
    targets: [marker-1]
  - text: the pen that isn't the Bic
    kind: negation
    targets: [pen-2]
  - text: my head is absolutely pounding
    kind: need
    targets: [bottle-1]
  - text: I have to cut this receipt in half, what can I use
    kind: use
    targets: [scissors-1]
  - text: the tea or the Red Bull, whichever, I need a pick-me-up
    kind: alternative
    targets: [mug-1, can-1]
  - text: something red to write with, not a marker
    kind: combined
    targets: [pen-2]
  - text: I was writing with the black one a minute ago, hand it back
    kind: reference
    targets: [pen-1]
objects:
  - {id: pad-1, category: legal pad, color: yellow, position: [0.00, 0.20, 0.01]}
  - {id: pen-1, category: pen, brand: bic, color: black, kind: ballpoint, rests_on: pad-1, position: [-0.03, 0.20, 0.02]}
  - {id: pen-2, category: pen, brand: pilot, color: red, kind: gel pen, rests_on: pad-1, position: [0.04, 0.22, 0.02]}
  - {id: marker-1, category: marker, brand: sharpie, color: green, position: [0.20, 0.25, 0.01]}
  - {id: stapler-1, category: stapler, position: [0.28, 0.28, 0.03]}
  - {id: scissors-1, category: scissors, color: orange, position: [-0.25, 0.15, 0.01]}
  - {id: tape-1, category: tape, brand: scotch, position: [-0.30, 0.30, 0.02]}
  - {id: mug-1, category: mug, material: ceramic, contents: green tea, state: cold, position: [0.35, 0.10, 0.05]}
  - {id: can-1, category: can, brand: red bull, contents: energy drink, position: [0.10, 0.55, 0.06]}
  - {id: bar-1, category: granola bar, position: [-0.10, 0.35, 0.01]}
  - {id: bottle-1, category: pill bottle, brand: advil, contents: ibuprofen, position: [0.45, 0.55, 0.04]}
