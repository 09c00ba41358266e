name: g1-dining-table-birthday
batch: grounding-r1
description: >-
  Dining table at a birthday party: a chocolate birthday cake with candles, a cake knife,
  a stack of paper plates, a pile of plastic forks, a lighter, a box of party hats, a bottle
  of Coke, a bottle of orange Fanta, a bowl of gummy bears and a present wrapped in shiny
  paper.
requests:
- text: something to light the candles
  targets: [lighter-1]
  kind: use
- text: something to cut the cake
  targets: [cakeknife-1]
  kind: use
- text: an orange soda or a cola
  targets: [fanta-1, coke-1]
  kind: alternative
- text: something sweet to eat that isn't chocolate
  targets: [gummies-1]
  kind: combined
  why: the cake is chocolate; the sodas are drinks
- text: that wrapped thing
  targets: [present-1]
  kind: reference
objects:
- id: cake-1
  category: cake
  position: [-0.494, 0.22, 0.04]
  flavor: chocolate
  kind: birthday
- id: cakeknife-1
  category: knife
  position: [-0.318, 0.197, 0.01]
  kind: cake knife
- id: plates-1
  category: plate
  position: [-0.158, 0.214, 0.01]
  material: paper
  state: stacked
- id: forks-1
  category: fork
  position: [0.016, 0.213, 0.01]
  material: plastic
  state: pile
- id: lighter-1
  category: lighter
  position: [0.154, 0.184, 0.04]
- id: hats-1
  category: box
  position: [0.317, 0.227, 0.07]
  contents: party hats
- id: coke-1
  category: bottle
  position: [0.467, 0.204, 0.12]
  brand: coke
- id: fanta-1
  category: bottle
  position: [-0.485, 0.399, 0.12]
  brand: fanta
  flavor: orange
- id: gummies-1
  category: bowl
  position: [-0.332, 0.414, 0.04]
  contents: gummy bears
- id: present-1
  category: present
  position: [-0.166, 0.396, 0.04]
  state: wrapped
  wrapping: shiny paper
