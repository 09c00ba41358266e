name: g14a-bathroom-shelf
batch: "grounding-r14a"
description: >
  The bathroom shelf has a tube of Colgate toothpaste, a blue toothbrush and a
  green toothbrush, a bottle of Listerine, a bar of Dove soap and a bottle of
  Head & Shoulders shampoo. There is a disposable razor, a can of Gillette
  shaving foam, a jar of cotton balls, a pair of nail clippers, a tub of Nivea
  cream and a box of Band-Aids.
requests:
  - text: "Grab me the Listerine?"
    kind: brand
    targets: [bottle-1]
  - text: "My hands are so dry they're cracking."
    kind: need
    targets: [tub-1]
  - text: "I need a toothbrush."
    kind: category
    targets: [toothbrush-1, toothbrush-2]
  - text: "Not the blue toothbrush, the other one."
    kind: negation
    targets: [toothbrush-2]
  - text: "Something to trim my nails with"
    kind: use
    targets: [clippers-1]
  - text: "Anything sharp up there? Careful."
    kind: property
    targets: [razor-1, clippers-1]
  - text: "Shampoo or soap, I'm about to jump in the shower."
    kind: alternative
    targets: [bottle-2, soap-1]
  - text: "I just nicked myself with that thing, get it away from the sink."
    kind: reference
    targets: [razor-1]
objects:
  - id: toothpaste-1
    category: toothpaste
    brand: colgate
    position: [-0.40, 0.10, 0.02]
  - id: toothbrush-1
    category: toothbrush
    color: blue
    position: [-0.32, 0.12, 0.01]
  - id: toothbrush-2
    category: toothbrush
    color: green
    position: [-0.28, 0.14, 0.01]
  - id: bottle-1
    category: bottle
    brand: listerine
    contents: mouthwash
    position: [-0.18, 0.12, 0.10]
  - id: soap-1
    category: soap
    brand: dove
    position: [-0.08, 0.10, 0.02]
  - id: bottle-2
    category: bottle
    brand: head & shoulders
    contents: shampoo
    position: [0.00, 0.12, 0.10]
  - id: razor-1
    category: razor
    kind: disposable
    position: [0.10, 0.08, 0.01]
  - id: can-1
    category: can
    brand: gillette
    contents: shaving foam
    position: [0.18, 0.12, 0.09]
  - id: jar-1
    category: jar
    contents: cotton balls
    position: [0.27, 0.12, 0.05]
  - id: clippers-1
    category: nail clippers
    position: [0.34, 0.08, 0.01]
  - id: tub-1
    category: tub
    brand: nivea
    contents: cream
    position: [0.40, 0.12, 0.03]
  - id: box-1
    category: box
    brand: band-aid
    contents: adhesive bandages
    position: [0.47, 0.12, 0.04]
