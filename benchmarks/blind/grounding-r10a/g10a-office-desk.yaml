name: g10a-office-desk
batch: "grounding-r10a"
description: >
  An office desk with a closed laptop in the middle. Around it are a black
  Sharpie, two blue Bic ballpoint pens, a yellow highlighter, a stapler, a pad
  of sticky notes, a white mug of coffee left over from this morning that has
  gone cold, a bottle of Advil, and a pair of scissors.
requests:
  - text: Ugh, my head is pounding.
    kind: need
    targets: [bottle-1]
  - text: Toss me the Sharpie.
    kind: brand
    targets: [marker-1]
  - text: Pass me a pen, please.
    kind: category
    targets: [pen-1, pen-2]
    why: the two Bics are the pens; the Sharpie is a marker and the highlighter is a highlighter
  - text: Something to write with, just not one of the Bics.
    kind: negation
    targets: [marker-1, highlighter-1]
  - text: I have to cut this receipt in half.
    kind: use
    targets: [scissors-1]
  - text: Anything with caffeine around here?
    kind: property
    targets: [mug-1]
  - text: That coffee from this morning, bring it here and I'll dump it.
    kind: reference
    targets: [mug-1]
  - text: Got a pencil? Or a crayon, even?
    kind: alternative
    targets: []
    why: the desk has pens, a marker and a highlighter but no pencil or crayon
objects:
  - id: laptop-1
    category: laptop
    state: closed
    position: [0.00, 0.40, 0.01]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.35, 0.22, 0.01]
  - id: pen-1
    category: pen
    brand: bic
    kind: ballpoint
    color: blue
    position: [-0.28, 0.18, 0.01]
  - id: pen-2
    category: pen
    brand: bic
    kind: ballpoint
    color: blue
    position: [-0.25, 0.20, 0.01]
  - id: highlighter-1
    category: highlighter
    color: yellow
    position: [-0.20, 0.25, 0.01]
  - id: stapler-1
    category: stapler
    position: [0.32, 0.50, 0.03]
  - id: notes-1
    category: sticky note pad
    position: [-0.40, 0.40, 0.01]
  - id: mug-1
    category: mug
    color: white
    contents: coffee
    temperature: cold
    position: [0.40, 0.25, 0.05]
  - id: bottle-1
    category: pill bottle
    brand: advil
    contents: ibuprofen
    position: [0.48, 0.45, 0.05]
  - id: scissors-1
    category: scissors
    position: [0.22, 0.15, 0.01]
