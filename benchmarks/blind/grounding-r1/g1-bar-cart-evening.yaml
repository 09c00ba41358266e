name: g1-bar-cart-evening
batch: grounding-r1
description: >-
  A bar cart holds a bottle of Jack Daniel's whiskey, a bottle of Bombay Sapphire gin, a bottle
  of Schweppes tonic water, a can of Coke, a lemon, a bowl of ice, a steel cocktail shaker,
  an empty tumbler and an empty wine glass.
requests:
- text: something alcoholic
  targets: [jack-1, gin-1]
  kind: property
- text: a mixer
  targets: [tonic-1, coke-1]
  kind: category
- text: something to pour my drink into
  targets: [tumbler-1, wineglass-1]
  kind: use
  why: the shaker is for mixing, not drinking from
- text: a spirit that isn't whiskey
  targets: [gin-1]
  kind: negation
- text: something with caffeine
  targets: [coke-1]
  kind: property
  why: tonic water has quinine, not caffeine
objects:
- id: jack-1
  category: bottle
  position: [-0.466, 0.192, 0.12]
  brand: jack daniel's
  contents: whiskey
- id: gin-1
  category: bottle
  position: [-0.322, 0.181, 0.12]
  brand: bombay sapphire
  contents: gin
- id: tonic-1
  category: bottle
  position: [-0.154, 0.215, 0.12]
  brand: schweppes
  contents: tonic water
- id: coke-1
  category: can
  position: [-0.019, 0.228, 0.06]
  brand: coke
- id: lemon-1
  category: lemon
  position: [0.146, 0.175, 0.04]
- id: icebowl-1
  category: bowl
  position: [0.319, 0.229, 0.04]
  contents: ice
- id: shaker-1
  category: cocktail shaker
  position: [0.476, 0.216, 0.04]
  material: steel
- id: tumbler-1
  category: glass
  position: [-0.485, 0.406, 0.06]
  kind: tumbler
  state: empty
- id: wineglass-1
  category: glass
  position: [-0.318, 0.393, 0.06]
  kind: wine glass
  state: empty
