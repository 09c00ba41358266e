name: g12a-office-desk
batch: "grounding-r12a"
description: >
  An office desk with a silver Apple laptop, a green mug of half-drunk green
  tea, a blue Bic pen, a red pen, a yellow Stabilo highlighter, a pad of yellow
  Post-it notes, a black stapler, a pair of scissors, a steel water bottle, a
  Nature Valley granola bar, a tape dispenser and a sealed envelope.
requests:
  - text: "hang on, I've got to jot down this number before I forget it"
    kind: need
    targets: [pen-1, pen-2, notes-1]
    why: Either pen works, and the Post-its are somewhere to write it.
  - text: "is there something I can open this envelope with?"
    kind: use
    targets: [scissors-1]
  - text: "hand me the Bic, would you"
    kind: brand
    targets: [pen-1]
  - text: "anything to drink apart from the tea?"
    kind: negation
    targets: [bottle-1]
  - text: "something yellow"
    kind: property
    targets: [highlighter-1, notes-1]
  - text: "either the stapler or the tape, I just need these pages to stay together"
    kind: alternative
    targets: [stapler-1, tape-1]
  - text: "something to write with that isn't a highlighter and isn't blue"
    kind: combined
    targets: [pen-2]
  - text: "do you see a Sharpie anywhere on there?"
    kind: brand
    targets: []
    why: The only pen brands are Bic and a Stabilo highlighter; no Sharpie.
objects:
  - id: laptop-1
    category: laptop
    brand: apple
    color: silver
    position: [0.00, 0.45, 0.01]
  - id: mug-1
    category: mug
    contents: green tea
    color: green
    state: half-drunk
    position: [0.35, 0.30, 0.05]
  - id: pen-1
    category: pen
    brand: bic
    color: blue
    position: [-0.30, 0.20, 0.01]
  - id: pen-2
    category: pen
    color: red
    position: [-0.27, 0.22, 0.01]
  - id: highlighter-1
    category: highlighter
    brand: stabilo
    color: yellow
    position: [-0.24, 0.24, 0.01]
  - id: notes-1
    category: sticky notes
    brand: post-it
    color: yellow
    position: [-0.40, 0.30, 0.01]
  - id: stapler-1
    category: stapler
    color: black
    position: [-0.50, 0.50, 0.03]
  - id: scissors-1
    category: scissors
    position: [-0.15, 0.15, 0.01]
  - id: bottle-1
    category: bottle
    contents: water
    material: steel
    position: [0.50, 0.45, 0.12]
  - id: bar-1
    category: granola bar
    brand: nature valley
    position: [0.25, 0.15, 0.01]
  - id: tape-1
    category: tape dispenser
    position: [-0.45, 0.60, 0.04]
  - id: envelope-1
    category: envelope
    state: sealed
    position: [0.15, 0.20, 0.005]
