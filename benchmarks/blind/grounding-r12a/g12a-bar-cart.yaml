name: g12a-bar-cart
batch: "grounding-r12a"
description: >
  A bar cart: a green bottle of Tanqueray gin, a bottle of Jack Daniel's
  whiskey, a bottle of Fever-Tree tonic water, a bottle of Absolut vodka, a can
  of Diet Coke, an ice bucket full of ice, a steel cocktail shaker, two limes
  (one whole, one cut in half), an empty tumbler, an empty martini glass, a
  bottle opener and a jar of Luxardo cherries.
requests:
  - text: "the Jack, please"
    kind: brand
    targets: [bottle-2]
  - text: "I'm not drinking tonight, is there anything without alcohol?"
    kind: property
    targets: [bottle-3, can-1]
  - text: "my drink's gone completely warm"
    kind: need
    targets: [bucket-1]
  - text: "any glass except the martini one"
    kind: negation
    targets: [glass-1]
  - text: "gin or vodka, I'll make the martini with whichever"
    kind: alternative
    targets: [bottle-1, bottle-4]
  - text: "the lime you already cut, pass me that one"
    kind: reference
    targets: [lime-2]
  - text: "something to get the cap off this beer"
    kind: use
    targets: [opener-1]
  - text: "a clear spirit that isn't gin"
    kind: combined
    targets: [bottle-4]
    why: Vodka is the clear spirit left; tonic is clear but not a spirit, and whiskey is brown.
objects:
  - id: bottle-1
    category: bottle
    brand: tanqueray
    contents: gin
    color: green
    position: [-0.30, 0.30, 0.15]
  - id: bottle-2
    category: bottle
    brand: jack daniel's
    contents: whiskey
    position: [-0.18, 0.30, 0.13]
  - id: bottle-3
    category: bottle
    brand: fever-tree
    contents: tonic water
    position: [-0.06, 0.30, 0.10]
  - id: bottle-4
    category: bottle
    brand: absolut
    contents: vodka
    position: [0.06, 0.30, 0.14]
  - id: can-1
    category: can
    brand: diet coke
    contents: cola
    position: [0.18, 0.28, 0.06]
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [0.35, 0.25, 0.10]
  - id: shaker-1
    category: cocktail shaker
    material: steel
    position: [0.30, 0.05, 0.11]
  - id: lime-1
    category: lime
    state: whole
    position: [-0.10, 0.08, 0.03]
  - id: lime-2
    category: lime
    state: cut in half
    position: [-0.05, 0.08, 0.02]
  - id: glass-1
    category: tumbler
    state: empty
    position: [0.10, 0.06, 0.05]
  - id: glass-2
    category: martini glass
    state: empty
    position: [0.18, 0.08, 0.08]
  - id: opener-1
    category: bottle opener
    position: [-0.25, 0.05, 0.01]
  - id: jar-1
    category: jar
    brand: luxardo
    contents: cocktail cherries
    position: [0.40, 0.05, 0.06]
