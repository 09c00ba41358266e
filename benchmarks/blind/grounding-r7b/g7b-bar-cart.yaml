name: g7b-bar-cart
batch: "grounding-r7b"
description: >
  A bar cart. Along the back stand a bottle of Tanqueray gin, a bottle of
  Jameson whiskey, a bottle of Absolut vodka, a bottle of Fever-Tree tonic water
  and a can of Canada Dry ginger ale. In front there is a small bowl holding two
  limes, a cocktail shaker, a jigger, a bottle opener, an empty tumbler and an
  ice bucket full of ice.
requests:
  - text: "Pour me a spirit, any kind."
    kind: category
    targets: [bottle-1, bottle-2, bottle-3]
  - text: "A splash of Jameson, please."
    kind: brand
    targets: [bottle-2]
  - text: "Something with bubbles in it."
    kind: property
    targets: [bottle-4, can-1]
  - text: "My drink's gone lukewarm."
    kind: need
    targets: [bucket-1]
  - text: "Gin or vodka, surprise me."
    kind: alternative
    targets: [bottle-1, bottle-3]
  - text: "What do I measure out a shot with?"
    kind: use
    targets: [jigger-1]
  - text: "A mixer that isn't the ginger ale."
    kind: negation
    targets: [bottle-4]
  - text: "Where's that bottle of rum we opened last night? Bring it over."
    kind: reference
    targets: []
    why: "There is no rum on the cart."
objects:
  - id: bottle-1
    category: bottle
    brand: tanqueray
    contents: gin
    position: [-0.30, 0.40, 0.15]
  - id: bottle-2
    category: bottle
    brand: jameson
    contents: whiskey
    position: [-0.18, 0.40, 0.15]
  - id: bottle-3
    category: bottle
    brand: absolut
    contents: vodka
    position: [-0.06, 0.40, 0.15]
  - id: bottle-4
    category: bottle
    brand: fever-tree
    contents: tonic water
    position: [0.06, 0.40, 0.10]
  - id: can-1
    category: can
    brand: canada dry
    contents: ginger ale
    position: [0.16, 0.40, 0.06]
  - id: bowl-1
    category: bowl
    position: [-0.30, 0.15, 0.03]
  - id: lime-1
    category: lime
    in: bowl-1
    position: [-0.32, 0.15, 0.04]
  - id: lime-2
    category: lime
    in: bowl-1
    position: [-0.28, 0.16, 0.04]
  - id: shaker-1
    category: cocktail shaker
    position: [-0.15, 0.18, 0.10]
  - id: jigger-1
    category: jigger
    position: [-0.05, 0.15, 0.03]
  - id: opener-1
    category: bottle opener
    position: [0.05, 0.12, 0.01]
  - id: tumbler-1
    category: tumbler
    state: empty
    position: [0.15, 0.18, 0.05]
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [0.30, 0.25, 0.10]
