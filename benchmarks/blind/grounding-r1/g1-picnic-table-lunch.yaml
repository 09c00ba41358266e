name: g1-picnic-table-lunch
batch: grounding-r1
description: >-
  Picnic table: a can of Sprite, a can of Dr Pepper, a bottle of lemonade, a bag of cool ranch
  Doritos, a can of original Pringles, a ham sandwich wrapped in foil, a red apple, a plastic
  bowl with a bunch of grapes in it, and a stack of paper napkins.
requests:
- text: some fruit
  targets: [apple-1, grapes-1]
  kind: category
- text: something salty to snack on
  targets: [doritos-1, pringles-1]
  kind: property
  why: the chips; the sandwich is a meal rather than a salty snack
- text: my fingers are all greasy from the chips
  targets: [napkins-1]
  kind: need
- text: something to drink that has no caffeine
  targets: [sprite-1, lemonade-1]
  kind: negation
  why: Dr Pepper contains caffeine
- text: the Dr Pepper or the lemonade
  targets: [drpepper-1, lemonade-1]
  kind: alternative
objects:
- id: sprite-1
  category: can
  position: [-0.477, 0.177, 0.06]
  brand: sprite
- id: drpepper-1
  category: can
  position: [-0.324, 0.224, 0.06]
  brand: dr pepper
- id: lemonade-1
  category: bottle
  position: [-0.14, 0.227, 0.12]
  contents: lemonade
- id: doritos-1
  category: bag
  position: [-0.016, 0.214, 0.09]
  brand: doritos
  flavor: cool ranch
- id: pringles-1
  category: can
  position: [0.156, 0.217, 0.06]
  brand: pringles
  flavor: original
- id: sandwich-1
  category: sandwich
  position: [0.316, 0.182, 0.04]
  filling: ham
  wrapping: foil
- id: apple-1
  category: apple
  position: [0.485, 0.223, 0.04]
  color: red
- id: bowl-1
  category: bowl
  position: [-0.484, 0.381, 0.04]
  material: plastic
- id: grapes-1
  category: grapes
  position: [-0.492, 0.369, 0.05]
  in: bowl-1
- id: napkins-1
  category: napkin
  position: [-0.328, 0.385, 0.04]
  material: paper
  state: stacked
