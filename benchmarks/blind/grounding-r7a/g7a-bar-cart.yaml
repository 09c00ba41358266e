name: g7a-bar-cart
batch: "grounding-r7a"
description: >
  A bar cart. On top are a bottle of Jameson whiskey, a green bottle of
  Tanqueray gin, a bottle of Absolut vodka, a bottle of Schweppes tonic water
  and a green can of Canada Dry ginger ale. There is an ice bucket full of ice,
  a cocktail shaker, an empty tumbler, an empty martini glass, a small bowl with
  two limes, a jar of olives and a bottle opener.
requests:
  - kind: category
    text: bring me one of the clear spirits
    targets: [bottle-2, bottle-3]
  - kind: brand
    text: I'll have the Jameson, just bring the bottle
    targets: [bottle-1]
  - kind: negation
    text: a mixer, but not the tonic
    targets: [can-1]
  - kind: property
    text: anything bubbly?
    targets: [bottle-4, can-1]
  - kind: use
    text: got something to pop the cap off this beer?
    targets: [opener-1]
  - kind: need
    text: my drink's gone warm
    targets: [bucket-1]
  - kind: reference
    text: those limes, hand me one of them
    targets: [lime-1, lime-2]
  - kind: combined
    text: the green bottle that isn't the gin
    targets: []
    why: The gin is the only green bottle; the ginger ale is green but a can.
objects:
  - id: bottle-1
    category: bottle
    brand: jameson
    contents: whiskey
    position: [-0.35, 0.30, 0.14]
  - id: bottle-2
    category: bottle
    brand: tanqueray
    contents: gin
    color: green
    position: [-0.25, 0.32, 0.14]
  - id: bottle-3
    category: bottle
    brand: absolut
    contents: vodka
    position: [-0.15, 0.30, 0.14]
  - id: bottle-4
    category: bottle
    brand: schweppes
    contents: tonic water
    position: [-0.05, 0.28, 0.10]
  - id: can-1
    category: can
    brand: canada dry
    contents: ginger ale
    color: green
    position: [0.05, 0.25, 0.06]
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [0.25, 0.35, 0.10]
  - id: shaker-1
    category: cocktail shaker
    position: [0.35, 0.20, 0.11]
  - id: glass-1
    category: tumbler
    state: empty
    position: [0.10, 0.10, 0.04]
  - id: glass-2
    category: martini glass
    state: empty
    position: [0.20, 0.10, 0.08]
  - id: bowl-1
    category: bowl
    position: [-0.30, 0.10, 0.03]
  - id: lime-1
    category: lime
    position: [-0.31, 0.10, 0.04]
    in: bowl-1
  - id: lime-2
    category: lime
    position: [-0.28, 0.11, 0.04]
    in: bowl-1
  - id: jar-1
    category: jar
    contents: olives
    position: [0.40, 0.40, 0.06]
  - id: opener-1
    category: bottle opener
    position: [-0.10, 0.08, 0.01]
