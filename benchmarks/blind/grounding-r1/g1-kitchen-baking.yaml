name: g1-kitchen-baking
batch: grounding-r1
description: >-
  Baking things on the kitchen counter: a bag of King Arthur flour, a bag of Domino sugar,
  a carton of eggs, a plate with a stick of butter on it, a glass mixing bowl, a wooden spoon,
  a whisk, a measuring cup, a bar of Ghirardelli dark chocolate and a small bottle of vanilla
  extract.
requests:
- text: something to beat the eggs with
  targets: [whisk-1]
  kind: use
  why: a wooden spoon could do in a pinch, but most would hand over the whisk
- text: anything sweet
  targets: [sugar-1, choc-1]
  kind: property
  why: vanilla extract smells sweet but tastes bitter on its own
- text: a kitchen utensil
  targets: [woodspoon-1, whisk-1, measuringcup-1]
  kind: category
  why: >-
    a measuring cup is commonly counted among kitchen utensils; the bowl and plate are dishes
- text: the thing that's on the plate
  targets: [butter-1]
  kind: reference
- text: the Ghirardelli
  targets: [choc-1]
  kind: brand
objects:
- id: flour-1
  category: bag
  position: [-0.485, 0.189, 0.09]
  brand: king arthur
  contents: flour
- id: sugar-1
  category: bag
  position: [-0.309, 0.22, 0.09]
  brand: domino
  contents: sugar
- id: eggs-1
  category: carton
  position: [-0.147, 0.197, 0.1]
  contents: eggs
- id: plate-1
  category: plate
  position: [0.007, 0.198, 0.01]
- id: butter-1
  category: butter
  position: [0.007, 0.198, 0.05]
  rests_on: plate-1
  kind: stick
- id: bowl-1
  category: bowl
  position: [0.169, 0.193, 0.04]
  material: glass
  kind: mixing
- id: woodspoon-1
  category: spoon
  position: [0.34, 0.226, 0.01]
  material: wood
- id: whisk-1
  category: whisk
  position: [0.499, 0.176, 0.04]
- id: measuringcup-1
  category: measuring cup
  position: [-0.477, 0.416, 0.04]
- id: choc-1
  category: chocolate bar
  position: [-0.327, 0.415, 0.04]
  brand: ghirardelli
  kind: dark chocolate
- id: vanilla-1
  category: bottle
  position: [-0.168, 0.375, 0.12]
  contents: vanilla extract
  size: small
