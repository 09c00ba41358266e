name: g6a-office-desk
batch: "grounding-r6a"
description: >
  An office desk holding a Dell laptop, a blue Bic pen and a red pen, a black
  Sharpie, a yellow Stabilo highlighter, a pad of Post-it notes, a stapler, a
  pair of scissors, a tape dispenser, a half-drunk mug of cold tea, a plastic
  bottle of water and a Nature Valley granola bar.
requests:
  - text: Someone's reading me a phone number and I've got nothing to write with!
    kind: need
    targets: [pen-1, pen-2, marker-1]
    why: The two pens and the Sharpie all write; highlighter ink is too faint for a number.
  - text: Where's my Sharpie? Toss it over.
    kind: brand
    targets: [marker-1]
  - text: Give me a pen, anything but the Bic.
    kind: negation
    targets: [pen-2]
  - text: I need something to keep these pages together.
    kind: use
    targets: [stapler-1, tape-1]
    why: A stapler or tape would both hold pages together.
  - text: Got any snacks on there?
    kind: category
    targets: [bar-1]
  - text: Is there anything cold I could drink?
    kind: property
    targets: [mug-1]
    why: Only the tea is described as cold; the water's temperature isn't given.
  - text: Hand me the highlighter or the sticky notes, whichever you can reach.
    kind: alternative
    targets: [highlighter-1, pad-1]
  - text: I need something black to write with.
    kind: combined
    targets: [marker-1]
    why: The Sharpie is the only black writing tool; the pens are blue and red.
objects:
  - id: laptop-1
    category: laptop
    brand: dell
    position: [0.0, 0.4, 0.01]
  - id: pen-1
    category: pen
    brand: bic
    color: blue
    position: [0.3, 0.2, 0.005]
  - id: pen-2
    category: pen
    color: red
    position: [0.33, 0.22, 0.005]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [0.36, 0.18, 0.007]
  - id: highlighter-1
    category: highlighter
    brand: stabilo
    color: yellow
    position: [0.4, 0.24, 0.008]
  - id: pad-1
    category: sticky note pad
    brand: post-it
    position: [0.25, 0.3, 0.01]
  - id: stapler-1
    category: stapler
    position: [-0.4, 0.3, 0.03]
  - id: scissors-1
    category: scissors
    position: [-0.3, 0.2, 0.005]
  - id: tape-1
    category: tape dispenser
    position: [-0.45, 0.45, 0.04]
  - id: mug-1
    category: mug
    contents: tea
    state: cold
    position: [0.45, 0.45, 0.05]
  - id: bottle-1
    category: bottle
    contents: water
    material: plastic
    position: [0.55, 0.5, 0.1]
  - id: bar-1
    category: granola bar
    brand: nature valley
    position: [-0.2, 0.15, 0.01]
