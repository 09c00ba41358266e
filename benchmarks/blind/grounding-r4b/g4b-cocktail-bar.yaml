name: g4b-cocktail-bar
batch: "grounding-r4b"
description: >
  A home cocktail bar. There is a bottle of Smirnoff vodka, a bottle of Bombay
  Sapphire gin, a bottle of Jameson whiskey, a bottle of Schweppes tonic water,
  a can of Coca-Cola, a bottle of San Pellegrino sparkling water, a cocktail
  shaker, a bottle opener, a jar of olives, an empty martini glass, a tumbler
  full of ice, and a small bowl holding two limes.
requests:
  - text: "Which of these is a spirit? Bring me one."
    kind: category
    targets: [bottle-1, bottle-2, bottle-3]
  - text: "I want something with bubbles in it."
    kind: property
    targets: [bottle-4, can-1, bottle-5]
  - text: "Something bubbly with no alcohol and no sugar."
    kind: combined
    targets: [bottle-5]
    why: "Tonic and cola are sweetened; sparkling water is not."
  - text: "A mixer that's not fizzy."
    kind: negation
    targets: []
    why: "Tonic, cola and sparkling water are all carbonated."
  - text: "A lime or an olive for the garnish."
    kind: alternative
    targets: [lime-1, lime-2, jar-1]
  - text: "What do I mix the martini in?"
    kind: use
    targets: [shaker-1]
  - text: "My friend's the designated driver tonight. What can I offer her?"
    kind: need
    targets: [bottle-4, can-1, bottle-5]
    why: "The non-alcoholic drinks: tonic, cola and sparkling water."
  - text: "The Jameson, please."
    kind: brand
    targets: [bottle-3]
objects:
  - id: bottle-1
    category: bottle
    contents: vodka
    brand: smirnoff
    position: [-0.40, 0.50, 0.15]
  - id: bottle-2
    category: bottle
    contents: gin
    brand: bombay sapphire
    position: [-0.25, 0.52, 0.15]
  - id: bottle-3
    category: bottle
    contents: whiskey
    brand: jameson
    position: [-0.10, 0.55, 0.15]
  - id: bottle-4
    category: bottle
    contents: tonic water
    brand: schweppes
    position: [0.10, 0.50, 0.10]
  - id: can-1
    category: can
    contents: cola
    brand: coca-cola
    position: [0.25, 0.45, 0.06]
  - id: bottle-5
    category: bottle
    contents: sparkling water
    brand: san pellegrino
    position: [0.40, 0.50, 0.12]
  - id: shaker-1
    category: cocktail shaker
    position: [0.00, 0.25, 0.11]
  - id: opener-1
    category: bottle opener
    position: [0.30, 0.15, 0.01]
  - id: jar-1
    category: jar
    contents: olives
    position: [-0.30, 0.20, 0.06]
  - id: glass-1
    category: martini glass
    state: empty
    position: [0.15, 0.20, 0.08]
  - id: glass-2
    category: tumbler
    contents: ice
    position: [-0.15, 0.15, 0.05]
  - id: bowl-1
    category: bowl
    size: small
    position: [0.45, 0.20, 0.03]
  - id: lime-1
    category: lime
    position: [0.43, 0.20, 0.04]
    in: bowl-1
  - id: lime-2
    category: lime
    position: [0.47, 0.21, 0.04]
    in: bowl-1
