name: g1-kitchen-fruit-bowl
batch: grounding-r1
description: >-
  Kitchen counter with a wooden fruit bowl. In the bowl are a red apple, a green apple, an
  orange and a yellow banana. Next to the bowl are a yellow lemon, a bunch of purple grapes,
  a ripe avocado, a tomato and a vegetable peeler.
requests:
- text: an apple or an orange
  targets: [apple-red, apple-green, orange-1]
  kind: alternative
- text: a red fruit
  targets: [apple-red]
  kind: combined
  why: a tomato is botanically a fruit but most people treat it as a vegetable
- text: some fruit from the bowl, but not an apple
  targets: [orange-1, banana-1]
  kind: negation
- text: a pear
  targets: []
  kind: category
- text: that yellow one in the bowl
  targets: [banana-1]
  kind: reference
  why: the lemon is yellow too but it is beside the bowl, not in it
objects:
- id: bowl-1
  category: bowl
  position: [0.0, 0.45, 0.05]
  material: wood
- id: apple-red
  category: apple
  position: [-0.05, 0.48, 0.06]
  in: bowl-1
  color: red
- id: apple-green
  category: apple
  position: [0.05, 0.48, 0.06]
  in: bowl-1
  color: green
- id: orange-1
  category: orange
  position: [-0.04, 0.4, 0.06]
  in: bowl-1
- id: banana-1
  category: banana
  position: [0.05, 0.4, 0.06]
  in: bowl-1
  color: yellow
- id: lemon-1
  category: lemon
  position: [-0.25, 0.4, 0.03]
  color: yellow
- id: grapes-1
  category: grapes
  position: [-0.35, 0.25, 0.03]
  color: purple
- id: avocado-1
  category: avocado
  position: [0.25, 0.45, 0.04]
  state: ripe
- id: tomato-1
  category: tomato
  position: [0.38, 0.3, 0.035]
  color: red
- id: peeler-1
  category: peeler
  position: [0.15, 0.2, 0.01]
  kind: vegetable
