name: g14b-office-desk
batch: "grounding-r14b"
description: >
  An office desk with a black Sharpie, a blue Bic ballpoint pen, a yellow
  highlighter, a pad of Post-it notes, a stapler, a pair of scissors, a mug of
  tea that has gone cold, a bottle of Advil, a phone charger, and a half-eaten
  granola bar.
requests:
  - text: "My phone's on two percent."
    kind: need
    targets: [charger-1]
  - text: "Hand me my Advil, would you?"
    kind: brand
    targets: [bottle-1]
  - text: "I need something to cut this receipt in half."
    kind: use
    targets: [scissors-1]
  - text: "Is there anything to eat on this desk?"
    kind: category
    targets: [granola-bar-1]
  - text: "Something to write with, just not the Sharpie, it bleeds through the paper."
    kind: negation
    targets: [pen-1, highlighter-1]
    why: "The Bic is the obvious choice; a highlighter also marks paper and a person would likely take it."
  - text: "That tea's gone stone cold. Can you take it away for me?"
    kind: reference
    targets: [mug-1]
  - text: "Which of these writes in black? Give it here."
    kind: property
    targets: [marker-1]
  - text: "Tape or a stapler, whichever's closer."
    kind: alternative
    targets: [stapler-1]
    why: "There is no tape on the desk, only the stapler."
objects:
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.40, 0.20, 0.01]
  - id: pen-1
    category: pen
    brand: bic
    kind: ballpoint
    color: blue
    position: [-0.33, 0.22, 0.01]
  - id: highlighter-1
    category: highlighter
    color: yellow
    position: [-0.26, 0.19, 0.01]
  - id: sticky-notes-1
    category: sticky note pad
    brand: post-it
    position: [-0.10, 0.30, 0.01]
  - id: stapler-1
    category: stapler
    position: [0.10, 0.45, 0.03]
  - id: scissors-1
    category: scissors
    position: [0.22, 0.25, 0.01]
  - id: mug-1
    category: mug
    contents: tea
    state: cold
    position: [0.40, 0.35, 0.05]
  - id: bottle-1
    category: pill bottle
    brand: advil
    contents: ibuprofen
    position: [0.45, 0.55, 0.05]
  - id: charger-1
    category: phone charger
    position: [-0.20, 0.55, 0.01]
  - id: granola-bar-1
    category: granola bar
    state: half-eaten
    position: [0.05, 0.15, 0.01]
