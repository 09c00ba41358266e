name: g5b-home-office
batch: "grounding-r5b"
description: >
  A home office desk with a laptop, a black Moleskine notebook, a blue Bic
  pen, a yellow highlighter, a red Sharpie marker, a stapler, a pair of
  scissors, a roll of Scotch tape, a can of Diet Coke, a ceramic mug of tea
  that has gone cold, a bottle of Advil, and a pad of sticky notes.
requests:
  - text: "Got anything I could cut this coupon out with?"
    kind: use
    targets: [scissors-1]
  - text: "This headache is killing me."
    kind: need
    targets: [bottle-1]
    why: "Advil is the only painkiller on the desk."
  - text: "Toss me the Sharpie."
    kind: brand
    targets: [marker-1]
  - text: "Something to write with, just not the Bic."
    kind: negation
    targets: [marker-1, highlighter-1]
    why: "The Bic is the only pen; the marker and the highlighter both still write."
  - text: "The drink with caffeine that isn't fizzy."
    kind: combined
    targets: [mug-1]
    why: "Tea has caffeine and is still; the Diet Coke is fizzy."
  - text: "That black book I've been scribbling in all morning, pass it here."
    kind: reference
    targets: [notebook-1]
  - text: "The stapler or the tape, I just need these pages to stay together."
    kind: alternative
    targets: [stapler-1, tape-1]
  - text: "Anything sticky on the desk?"
    kind: property
    targets: [tape-1, pad-1]
    why: "Tape and sticky notes are both sticky."
objects:
  - id: laptop-1
    category: laptop
    position: [0.00, 0.45, 0.01]
  - id: notebook-1
    category: notebook
    brand: moleskine
    color: black
    position: [-0.30, 0.25, 0.01]
  - id: pen-1
    category: pen
    brand: bic
    color: blue
    position: [-0.18, 0.20, 0.005]
  - id: highlighter-1
    category: highlighter
    color: yellow
    position: [-0.14, 0.26, 0.008]
  - id: marker-1
    category: marker
    brand: sharpie
    color: red
    position: [-0.10, 0.22, 0.008]
  - id: stapler-1
    category: stapler
    position: [0.35, 0.40, 0.03]
  - id: scissors-1
    category: scissors
    position: [0.28, 0.18, 0.005]
  - id: tape-1
    category: tape
    brand: scotch
    position: [0.40, 0.25, 0.03]
  - id: can-1
    category: can
    contents: cola
    brand: diet coke
    position: [0.45, 0.55, 0.06]
  - id: mug-1
    category: mug
    contents: tea
    material: ceramic
    state: cold
    position: [0.30, 0.55, 0.05]
  - id: bottle-1
    category: pill bottle
    contents: ibuprofen
    brand: advil
    position: [-0.40, 0.55, 0.05]
  - id: pad-1
    category: sticky notes
    position: [-0.20, 0.40, 0.01]
