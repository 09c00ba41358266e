name: g10b-office-desk
batch: "grounding-r10b"
description: >
  An office desk with a Dell laptop, a blue Bic pen, a red pen, a black
  Sharpie marker, a lined notepad, a yellow pad of Post-it notes, a black
  stapler, a pair of scissors, a mug of tea that has gone cold, a bottle of
  water, a Nature Valley granola bar and a closed glasses case with a pair of
  reading glasses inside.
requests:
  - text: "I have to sign this form before the courier gets here."
    kind: need
    targets: [pen-1, pen-2, marker-1]
    why: any of the pens or the marker would do to sign.
  - text: "Where's my Sharpie? Pass it over."
    kind: brand
    targets: [marker-1]
  - text: "Could I borrow a pen? Not the Bic, though."
    kind: negation
    targets: [pen-2]
  - text: "I need something to fasten these pages together."
    kind: use
    targets: [stapler-1]
  - text: "Is there a snack anywhere on here?"
    kind: category
    targets: [bar-1]
  - text: "Open that case for me and hand me what's in it."
    kind: reference
    targets: [glasses-1]
  - text: "Got a highlighter or a pencil?"
    kind: alternative
    targets: []
    why: there is neither; the desk only has pens and a marker.
  - text: "Anything with caffeine in it?"
    kind: property
    targets: [mug-1]
    why: the tea has caffeine; the water does not.
objects:
  - id: laptop-1
    category: laptop
    brand: dell
    position: [0.00, 0.40, 0.01]
  - id: pen-1
    category: pen
    brand: bic
    color: blue
    position: [0.25, 0.20, 0.005]
  - id: pen-2
    category: pen
    color: red
    position: [0.28, 0.22, 0.005]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [0.32, 0.18, 0.008]
  - id: notepad-1
    category: notepad
    kind: lined
    position: [0.20, 0.08, 0.005]
  - id: postit-1
    category: sticky notes
    brand: "post-it"
    color: yellow
    position: [-0.25, 0.15, 0.01]
  - id: stapler-1
    category: stapler
    color: black
    position: [-0.35, 0.30, 0.03]
  - id: scissors-1
    category: scissors
    position: [-0.30, 0.08, 0.005]
  - id: mug-1
    category: mug
    contents: tea
    state: cold
    position: [0.40, 0.35, 0.05]
  - id: bottle-1
    category: bottle
    contents: water
    position: [0.47, 0.45, 0.11]
  - id: bar-1
    category: granola bar
    brand: nature valley
    position: [-0.15, 0.05, 0.01]
  - id: case-1
    category: glasses case
    state: closed
    position: [-0.45, 0.20, 0.02]
  - id: glasses-1
    category: glasses
    kind: reading
    position: [-0.45, 0.20, 0.02]
    in: case-1
