name: g13b-office-desk
batch: "grounding-r13b"
description: >
  An office desk holds a black Sharpie marker, a blue Bic ballpoint pen, a
  yellow highlighter, a pad of yellow Post-it notes, a stapler, a pair of
  scissors, a ceramic mug of green tea, a bottle of Dasani water, a half-eaten
  granola bar, and a pencil cup with two pencils in it.
requests:
  - text: "Quick, I have to jot down a phone number before I forget it."
    kind: need
    targets: [marker-1, pen-1, pencil-1, pencil-2]
    why: "Any ordinary writing tool; a highlighter is not for writing numbers."
  - text: "Where's my Sharpie got to? Hand it over."
    kind: brand
    targets: [marker-1]
  - text: "I want the key lines on this printout to stand out."
    kind: use
    targets: [highlighter-1]
  - text: "Give me something to write with, just not a pencil."
    kind: negation
    targets: [marker-1, pen-1]
    why: "The highlighter is not really a writing tool."
  - text: "Can I get a drink?"
    kind: category
    targets: [mug-1, bottle-1]
  - text: "Grab me the tape or the glue stick, whichever you see first."
    kind: alternative
    targets: []
    why: "There is no tape and no glue stick on the desk."
  - text: "The yellow thing I can stick on my monitor as a reminder."
    kind: combined
    targets: [notes-1]
  - text: "That snack I left half-finished, could you pass it back?"
    kind: reference
    targets: [bar-1]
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
    position: [-0.32, 0.18, 0.01]
  - id: highlighter-1
    category: highlighter
    color: yellow
    position: [-0.24, 0.22, 0.01]
  - id: notes-1
    category: sticky notes
    brand: post-it
    color: yellow
    position: [-0.10, 0.30, 0.01]
  - id: stapler-1
    category: stapler
    position: [0.05, 0.40, 0.03]
  - id: scissors-1
    category: scissors
    position: [0.15, 0.15, 0.01]
  - id: mug-1
    category: mug
    material: ceramic
    contents: green tea
    position: [0.35, 0.25, 0.05]
  - id: bottle-1
    category: bottle
    brand: dasani
    contents: water
    position: [0.45, 0.35, 0.10]
  - id: bar-1
    category: granola bar
    state: half-eaten
    position: [0.25, 0.10, 0.01]
  - id: cup-1
    category: pencil cup
    position: [-0.30, 0.45, 0.05]
  - id: pencil-1
    category: pencil
    position: [-0.31, 0.45, 0.08]
    in: cup-1
  - id: pencil-2
    category: pencil
    position: [-0.29, 0.45, 0.08]
    in: cup-1
