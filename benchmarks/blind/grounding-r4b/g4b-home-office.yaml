name: g4b-home-office
batch: "grounding-r4b"
description: >
  A home office desk. A Dell laptop sits in the middle with a Logitech mouse
  beside it. There is also a mug of tea that has gone cold, a chilled bottle of
  Evian water, an unopened can of Red Bull, a blue Bic pen, a red pen, a yellow
  Stabilo highlighter, a pad of Post-it notes, a stapler, a pair of scissors, a
  tape dispenser, a phone charger and a blank envelope.
requests:
  - text: "The tea I made this morning is still sitting there, isn't it? Hand it over."
    kind: reference
    targets: [mug-1]
  - text: "Anything I can trim this printout with?"
    kind: use
    targets: [scissors-1]
  - text: "I want the key figures in this report to jump out at whoever reads it."
    kind: need
    targets: [highlighter-1, pen-2]
    why: "The highlighter is the obvious fit; the red pen could circle them too."
  - text: "Give me a pen. Not the Bic, though."
    kind: negation
    targets: [pen-2]
  - text: "Which of these has caffeine in it?"
    kind: property
    targets: [can-1, mug-1]
    why: "Red Bull and tea both contain caffeine."
  - text: "Something cold to drink that won't keep me up tonight."
    kind: combined
    targets: [bottle-1]
    why: "The cold tea and the Red Bull both have caffeine; the chilled water has none."
  - text: "Can you slide the Logitech over to me?"
    kind: brand
    targets: [mouse-1]
  - text: "These pages need holding together. Stapler or tape, I don't mind which."
    kind: alternative
    targets: [stapler-1, tape-1]
objects:
  - id: laptop-1
    category: laptop
    brand: dell
    position: [0.00, 0.40, 0.01]
  - id: mouse-1
    category: mouse
    brand: logitech
    position: [0.30, 0.30, 0.02]
  - id: mug-1
    category: mug
    contents: tea
    state: cold
    position: [-0.40, 0.35, 0.05]
  - id: bottle-1
    category: bottle
    contents: water
    brand: evian
    state: chilled
    position: [-0.50, 0.50, 0.11]
  - id: can-1
    category: can
    contents: energy drink
    brand: red bull
    state: unopened
    position: [0.45, 0.55, 0.07]
  - id: pen-1
    category: pen
    brand: bic
    color: blue
    position: [0.15, 0.10, 0.01]
  - id: pen-2
    category: pen
    color: red
    position: [0.20, 0.12, 0.01]
  - id: highlighter-1
    category: highlighter
    brand: stabilo
    color: yellow
    position: [0.25, 0.08, 0.01]
  - id: notes-1
    category: sticky note pad
    brand: post-it
    position: [-0.20, 0.12, 0.01]
  - id: stapler-1
    category: stapler
    position: [-0.35, 0.15, 0.03]
  - id: scissors-1
    category: scissors
    position: [-0.10, 0.08, 0.01]
  - id: tape-1
    category: tape dispenser
    position: [-0.45, 0.10, 0.04]
  - id: charger-1
    category: phone charger
    position: [0.40, 0.70, 0.01]
  - id: envelope-1
    category: envelope
    state: blank
    position: [0.05, 0.15, 0.00]
