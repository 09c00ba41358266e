name: g11a-bar-cart
batch: "grounding-r11a"
description: >
  A bar cart with a bottle of Jack Daniel's, a bottle of Bombay Sapphire gin,
  a small bottle of Angostura bitters, two cans of Schweppes tonic water, a
  can of Coke, a bowl of lime wedges, a cocktail shaker, a jigger, a
  corkscrew, an ice bucket full of ice, and two empty rocks glasses.
requests:
  - text: "Grab me the Jack, would you?"
    kind: brand
    targets: [bottle-1]
  - text: "I need a mixer for this."
    kind: category
    targets: [can-1, can-2, can-3]
  - text: "A soft drink, but not the Coke."
    kind: negation
    targets: [can-1, can-2]
  - text: "I want something bitter in this."
    kind: property
    targets: [bottle-3, can-1, can-2]
    why: Angostura bitters is the obvious one; tonic water is bitter too.
  - text: "My drink's gone warm, ugh."
    kind: need
    targets: [bucket-1]
  - text: "How am I supposed to get this wine open?"
    kind: use
    targets: [corkscrew-1]
  - text: "Whiskey or gin, surprise me."
    kind: alternative
    targets: [bottle-1, bottle-2]
  - text: "Hand me a spirit, nothing clear though."
    kind: combined
    targets: [bottle-1]
    why: Gin is clear; whiskey is the only dark spirit; bitters are a flavoring, not what a person pours as a spirit.
objects:
  - id: bottle-1
    category: bottle
    brand: "jack daniel's"
    contents: "whiskey"
    position: [-0.30, 0.40, 0.15]
  - id: bottle-2
    category: bottle
    brand: "bombay sapphire"
    contents: "gin"
    position: [-0.18, 0.42, 0.15]
  - id: bottle-3
    category: bottle
    brand: "angostura"
    contents: "bitters"
    size: 1
    position: [-0.08, 0.38, 0.08]
  - id: can-1
    category: can
    brand: "schweppes"
    contents: "tonic water"
    position: [0.05, 0.40, 0.06]
  - id: can-2
    category: can
    brand: "schweppes"
    contents: "tonic water"
    position: [0.12, 0.41, 0.06]
  - id: can-3
    category: can
    brand: "coca-cola"
    contents: "cola"
    position: [0.20, 0.40, 0.06]
  - id: bowl-1
    category: bowl
    contents: "lime wedges"
    position: [0.30, 0.25, 0.03]
  - id: shaker-1
    category: cocktail shaker
    position: [-0.30, 0.20, 0.10]
  - id: jigger-1
    category: jigger
    position: [-0.18, 0.18, 0.03]
  - id: corkscrew-1
    category: corkscrew
    position: [-0.08, 0.15, 0.01]
  - id: bucket-1
    category: ice bucket
    contents: "ice"
    position: [0.40, 0.45, 0.10]
  - id: glass-1
    category: rocks glass
    state: "empty"
    position: [0.10, 0.18, 0.04]
  - id: glass-2
    category: rocks glass
    state: "empty"
    position: [0.20, 0.18, 0.04]
