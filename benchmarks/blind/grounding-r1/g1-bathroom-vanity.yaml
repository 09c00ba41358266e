name: g1-bathroom-vanity
batch: grounding-r1
description: >-
  Bathroom vanity: a bottle of Neutrogena face wash, a jar of Nivea cream, a bottle of Cetaphil
  lotion, a tube of Maybelline mascara, a red lipstick, a pink lipstick, a bottle of nail
  polish remover, a bag of cotton pads, a hair dryer and a pair of nail clippers.
requests:
- text: my skin feels really dry
  targets: [nivea-1, cetaphil-1]
  kind: need
- text: a lipstick that isn't red
  targets: [lipstick-pink]
  kind: negation
- text: something to take off my old nail polish
  targets: [remover-1, pads-1]
  kind: use
  why: the remover, applied with cotton pads
- text: the Maybelline
  targets: [mascara-1]
  kind: brand
- text: my hair is still soaking wet
  targets: [dryer-1]
  kind: need
objects:
- id: neutrogena-1
  category: bottle
  position: [-0.466, 0.194, 0.12]
  brand: neutrogena
  contents: face wash
- id: nivea-1
  category: jar
  position: [-0.337, 0.222, 0.06]
  brand: nivea
  contents: cream
- id: cetaphil-1
  category: bottle
  position: [-0.17, 0.182, 0.12]
  brand: cetaphil
  contents: lotion
- id: mascara-1
  category: mascara
  position: [-0.007, 0.208, 0.04]
  brand: maybelline
  kind: tube
- id: lipstick-red
  category: lipstick
  position: [0.178, 0.22, 0.04]
  color: red
- id: lipstick-pink
  category: lipstick
  position: [0.334, 0.18, 0.04]
  color: pink
- id: remover-1
  category: bottle
  position: [0.495, 0.193, 0.12]
  contents: nail polish remover
- id: pads-1
  category: bag
  position: [-0.498, 0.403, 0.09]
  contents: cotton pads
- id: dryer-1
  category: hair dryer
  position: [-0.335, 0.418, 0.04]
- id: clippers-1
  category: nail clippers
  position: [-0.142, 0.391, 0.04]
