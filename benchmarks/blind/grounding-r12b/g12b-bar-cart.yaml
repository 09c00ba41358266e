name: g12b-bar-cart
batch: "grounding-r12b"
description: >
  A brass bar cart. On the top shelf are a bottle of Jack Daniel's whiskey, a
  bottle of Bombay Sapphire gin, a little bottle of Angostura bitters, two cans
  of Schweppes tonic water and a can of Canada Dry ginger ale. Beside them are a
  bowl of lemon wedges, a jar of maraschino cherries, a cocktail shaker, a
  jigger, an ice bucket full of ice and two empty rocks glasses.
requests:
  - text: grab me a mixer
    kind: category
    targets: [can-1, can-2, can-3]
    why: tonic and ginger ale are the mixers; bitters is a flavouring, not a mixer
  - text: I'll pour my own Jack, just hand me the bottle
    kind: brand
    targets: [bottle-1]
  - text: my friend doesn't drink - what can I offer her?
    kind: need
    targets: [can-1, can-2, can-3]
    why: the soft drinks; bitters is alcoholic
  - text: gin or whiskey, surprise me
    kind: alternative
    targets: [bottle-1, bottle-2]
  - text: I want to measure out a proper shot
    kind: use
    targets: [jigger-1]
  - text: those glasses are empty - give me one and I'll fix us a drink
    kind: reference
    targets: [glass-1, glass-2]
  - text: a fizzy mixer that isn't tonic
    kind: combined
    targets: [can-3]
  - text: any spirit but the gin
    kind: negation
    targets: [bottle-1]
    why: whiskey is the other spirit; bitters isn't something you drink as a spirit
objects:
  - {id: bottle-1, category: bottle, brand: jack daniel's, contents: whiskey, position: [-0.30, 0.30, 0.14]}
  - {id: bottle-2, category: bottle, brand: bombay sapphire, contents: gin, position: [-0.18, 0.32, 0.14]}
  - {id: bottle-3, category: bottle, brand: angostura, contents: bitters, size: small, position: [-0.08, 0.30, 0.07]}
  - {id: can-1, category: can, brand: schweppes, contents: tonic water, position: [0.02, 0.30, 0.06]}
  - {id: can-2, category: can, brand: schweppes, contents: tonic water, position: [0.09, 0.30, 0.06]}
  - {id: can-3, category: can, brand: canada dry, contents: ginger ale, position: [0.16, 0.31, 0.06]}
  - {id: bowl-1, category: bowl, contents: lemon wedges, position: [0.28, 0.18, 0.03]}
  - {id: jar-1, category: jar, contents: maraschino cherries, position: [0.36, 0.20, 0.05]}
  - {id: shaker-1, category: cocktail shaker, position: [-0.28, 0.12, 0.11]}
  - {id: jigger-1, category: jigger, position: [-0.16, 0.10, 0.03]}
  - {id: bucket-1, category: ice bucket, contents: ice, position: [0.00, 0.12, 0.10]}
  - {id: glass-1, category: rocks glass, state: empty, position: [0.14, 0.10, 0.04]}
  - {id: glass-2, category: rocks glass, state: empty, position: [0.22, 0.10, 0.04]}
