name: g1-kitchen-hot-drinks
batch: grounding-r1
description: >-
  By the kettle: a blue mug of hot black coffee, a white mug of hot chamomile tea, a red mug
  of hot chocolate with marshmallows floating on top, a tall glass of iced coffee, a jar of
  Nescafe instant coffee, a box of Lipton tea bags, a carton of oat milk, a sugar bowl and
  a teaspoon.
requests:
- text: a hot drink with caffeine
  targets: [coffee-1]
  kind: combined
  why: chamomile is caffeine-free; hot chocolate has only a trace
- text: something to help me sleep
  targets: [tea-1]
  kind: need
- text: a coffee that isn't hot
  targets: [iced-1]
  kind: negation
- text: something to stir my tea
  targets: [spoon-1]
  kind: use
- text: that one with the marshmallows
  targets: [cocoa-1]
  kind: reference
objects:
- id: coffee-1
  category: mug
  position: [-0.495, 0.19, 0.05]
  color: blue
  contents: coffee
  temperature: hot
  kind: black
- id: tea-1
  category: mug
  position: [-0.321, 0.211, 0.05]
  color: white
  contents: tea
  flavor: chamomile
  temperature: hot
- id: cocoa-1
  category: mug
  position: [-0.171, 0.197, 0.05]
  color: red
  contents: hot chocolate
  temperature: hot
  topping: marshmallows
- id: iced-1
  category: glass
  position: [-0.012, 0.177, 0.06]
  contents: iced coffee
  temperature: cold
  size: tall
- id: nescafe-1
  category: jar
  position: [0.162, 0.204, 0.06]
  brand: nescafe
  contents: instant coffee
- id: lipton-1
  category: box
  position: [0.311, 0.226, 0.07]
  brand: lipton
  contents: tea bags
- id: oatmilk-1
  category: carton
  position: [0.47, 0.192, 0.1]
  contents: oat milk
- id: sugar-1
  category: bowl
  position: [-0.472, 0.398, 0.04]
  contents: sugar
- id: spoon-1
  category: spoon
  position: [-0.335, 0.4, 0.01]
  kind: teaspoon
