name: g1-bar-cart-mixers
batch: grounding-r1
description: >-
  Bar cart: a bottle of Smirnoff vodka, a bottle of Bacardi rum, a bottle of Baileys Irish
  cream, a can of Canada Dry ginger ale, a can of Red Bull, a bottle of Ocean Spray cranberry
  juice, a lime, a steel jigger and a bag of pretzels.
requests:
- text: something non-alcoholic to drink
  targets: [canadadry-1, redbull-1, oceanspray-1]
  kind: negation
- text: a vodka or a rum
  targets: [smirnoff-1, bacardi-1]
  kind: alternative
- text: the Baileys
  targets: [baileys-1]
  kind: brand
- text: something salty to nibble on
  targets: [pretzels-1]
  kind: combined
- text: a cola
  targets: []
  kind: category
  why: ginger ale and Red Bull are not colas
objects:
- id: smirnoff-1
  category: bottle
  position: [-0.497, 0.216, 0.12]
  brand: smirnoff
  contents: vodka
- id: bacardi-1
  category: bottle
  position: [-0.338, 0.197, 0.12]
  brand: bacardi
  contents: rum
- id: baileys-1
  category: bottle
  position: [-0.177, 0.194, 0.12]
  brand: baileys
  contents: irish cream
- id: canadadry-1
  category: can
  position: [-0.008, 0.226, 0.06]
  brand: canada dry
  contents: ginger ale
- id: redbull-1
  category: can
  position: [0.152, 0.208, 0.06]
  brand: red bull
- id: oceanspray-1
  category: bottle
  position: [0.338, 0.23, 0.12]
  brand: ocean spray
  contents: cranberry juice
- id: lime-1
  category: lime
  position: [0.481, 0.19, 0.04]
- id: jigger-1
  category: jigger
  position: [-0.488, 0.38, 0.04]
  material: steel
- id: pretzels-1
  category: bag
  position: [-0.34, 0.39, 0.09]
  contents: pretzels
