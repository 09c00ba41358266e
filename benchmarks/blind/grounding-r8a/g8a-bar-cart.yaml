name: g8a-bar-cart
batch: "grounding-r8a"
description: >
  A bar cart with a bottle of Tanqueray gin, a bottle of Jameson Irish whiskey,
  a bottle of Absolut vodka, two cans of Schweppes tonic water, a can of
  Coca-Cola, a small bowl of lime wedges, a cocktail shaker, a jigger, a bottle
  opener, an ice bucket full of ice, and two empty tumblers.
requests:
  - text: Pour me something hard. Any of the spirits.
    kind: category
    targets: [bottle-1, bottle-2, bottle-3]
  - text: The Jameson, please.
    kind: brand
    targets: [bottle-2]
  - text: a mixer that isn't tonic
    kind: negation
    targets: [can-3]
  - text: Something bitter with no alcohol in it.
    kind: combined
    targets: [can-1, can-2]
    why: tonic water is bitter from quinine and non-alcoholic
  - text: My drink's gone warm.
    kind: need
    targets: [bucket-1]
  - text: What do I measure a shot with?
    kind: use
    targets: [jigger-1]
  - text: Rum or tequila, either one.
    kind: alternative
    targets: []
    why: the only spirits are gin, whiskey and vodka
  - text: one of those empty glasses
    kind: reference
    targets: [tumbler-1, tumbler-2]
objects:
  - {id: bottle-1, category: bottle, brand: tanqueray, contents: gin, position: [-0.40, 0.50, 0.15]}
  - {id: bottle-2, category: bottle, brand: jameson, contents: irish whiskey, position: [-0.30, 0.52, 0.15]}
  - {id: bottle-3, category: bottle, brand: absolut, contents: vodka, position: [-0.20, 0.50, 0.15]}
  - {id: can-1, category: can, brand: schweppes, contents: tonic water, position: [0.00, 0.40, 0.06]}
  - {id: can-2, category: can, brand: schweppes, contents: tonic water, position: [0.06, 0.40, 0.06]}
  - {id: can-3, category: can, brand: coca-cola, contents: cola, position: [0.13, 0.42, 0.06]}
  - {id: bowl-1, category: bowl, contents: lime wedges, size: small, position: [0.25, 0.20, 0.03]}
  - {id: shaker-1, category: cocktail shaker, position: [0.35, 0.45, 0.10]}
  - {id: jigger-1, category: jigger, position: [0.40, 0.25, 0.03]}
  - {id: opener-1, category: bottle opener, position: [0.48, 0.20, 0.01]}
  - {id: bucket-1, category: ice bucket, contents: ice, position: [0.50, 0.55, 0.10]}
  - {id: tumbler-1, category: tumbler, state: empty, position: [-0.15, 0.20, 0.05]}
  - {id: tumbler-2, category: tumbler, state: empty, position: [-0.05, 0.18, 0.05]}
