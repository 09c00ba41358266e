name: g1-hotel-minibar
batch: grounding-r1
description: >-
  Minibar things set out on the hotel desk: a can of Heineken, a miniature bottle of Absolut
  vodka, a can of Schweppes tonic, a bottle of Perrier, a Toblerone, a bag of Haribo gummy
  bears, a can of Planters salted peanuts and a bottle of Fiji water.
requests:
- text: water, the fizzy kind
  targets: [perrier-1]
  kind: combined
- text: something salty
  targets: [planters-1]
  kind: property
- text: anything to drink but alcohol
  targets: [tonic-1, perrier-1, fiji-1]
  kind: negation
- text: the Toblerone or the Haribo
  targets: [toblerone-1, haribo-1]
  kind: alternative
- text: a Coke
  targets: []
  kind: brand
objects:
- id: heineken-1
  category: can
  position: [-0.484, 0.217, 0.06]
  brand: heineken
  contents: beer
- id: absolut-1
  category: bottle
  position: [-0.311, 0.222, 0.12]
  brand: absolut
  contents: vodka
  size: miniature
- id: tonic-1
  category: can
  position: [-0.155, 0.211, 0.06]
  brand: schweppes
  contents: tonic water
- id: perrier-1
  category: bottle
  position: [0.004, 0.174, 0.12]
  brand: perrier
  contents: sparkling water
- id: toblerone-1
  category: chocolate bar
  position: [0.162, 0.188, 0.04]
  brand: toblerone
- id: haribo-1
  category: bag
  position: [0.306, 0.228, 0.09]
  brand: haribo
  contents: gummy bears
- id: planters-1
  category: can
  position: [0.484, 0.215, 0.06]
  brand: planters
  contents: peanuts
  flavor: salted
- id: fiji-1
  category: bottle
  position: [-0.466, 0.393, 0.12]
  brand: fiji
  contents: water
