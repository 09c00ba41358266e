name: g13a-office-desk
batch: "grounding-r13a"
description: >
  An office desk with a closed laptop, a black Sharpie marker, two Bic
  ballpoint pens (one blue, one red), a yellow Stabilo highlighter, a pad of
  yellow Post-it notes, a stapler, a small box of paper clips, a pair of
  scissors, a mug of coffee that has gone cold, a bottle of Advil and an
  unopened Clif Bar.
requests:
  - text: "Hand me the Sharpie, please."
    kind: brand
    targets: [marker-1]
  - text: "I need a red pen — not a Bic, though."
    kind: combined
    targets: []
    why: "the only red pen on the desk is a Bic"
  - text: "Can you find me something to keep these pages together?"
    kind: use
    targets: [stapler-1, box-1]
  - text: "My head is absolutely pounding."
    kind: need
    targets: [bottle-1]
  - text: "That coffee's stone cold now. Pass it over and I'll nuke it."
    kind: reference
    targets: [mug-1]
  - text: "Got anything sticky? I want to leave a note on his monitor."
    kind: property
    targets: [notes-1]
  - text: "Just a ballpoint, any colour."
    kind: category
    targets: [pen-1, pen-2]
  - text: "Either the highlighter or the Sharpie, doesn't matter which."
    kind: alternative
    targets: [highlighter-1, marker-1]
objects:
  - id: laptop-1
    category: laptop
    state: closed
    position: [0.0, 0.5, 0.01]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.35, 0.25, 0.01]
  - id: pen-1
    category: pen
    brand: bic
    kind: ballpoint
    color: blue
    position: [-0.3, 0.2, 0.01]
  - id: pen-2
    category: pen
    brand: bic
    kind: ballpoint
    color: red
    position: [-0.26, 0.22, 0.01]
  - id: highlighter-1
    category: highlighter
    brand: stabilo
    color: yellow
    position: [-0.2, 0.28, 0.01]
  - id: notes-1
    category: sticky note
    brand: post-it
    color: yellow
    position: [0.3, 0.25, 0.01]
  - id: stapler-1
    category: stapler
    position: [0.45, 0.45, 0.03]
  - id: box-1
    category: box
    contents: paper clips
    position: [0.4, 0.3, 0.01]
  - id: scissors-1
    category: scissors
    position: [-0.45, 0.4, 0.01]
  - id: mug-1
    category: mug
    contents: coffee
    state: cold
    position: [0.35, 0.6, 0.05]
  - id: bottle-1
    category: bottle
    brand: advil
    contents: ibuprofen
    position: [0.55, 0.6, 0.05]
  - id: bar-1
    category: energy bar
    brand: clif
    state: unopened
    position: [-0.5, 0.6, 0.01]
