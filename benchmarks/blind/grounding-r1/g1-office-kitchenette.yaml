name: g1-office-kitchenette
batch: grounding-r1
description: >-
  Office kitchenette counter: a Keurig coffee machine, a box of K-cups, a carton of half-and-half,
  a dirty red mug, a clean blue mug, a clean white mug, a bottle of Coke, a plate of glazed
  donuts, a banana and a roll of paper towels.
requests:
- text: a clean mug
  targets: [mug-blue, mug-white]
  kind: combined
- text: that mug needs a wash, can you give it to me?
  targets: [mug-red]
  kind: reference
  why: the mug that needs washing is the dirty one
- text: anything sweet
  targets: [donuts-1, coke-1, banana-1]
  kind: property
  why: a banana is sweet enough for most people
- text: a mug that isn't blue
  targets: [mug-red, mug-white]
  kind: negation
- text: I'm starving
  targets: [donuts-1, banana-1]
  kind: need
objects:
- id: keurig-1
  category: coffee machine
  position: [-0.466, 0.177, 0.04]
  brand: keurig
- id: kcups-1
  category: box
  position: [-0.338, 0.173, 0.07]
  contents: k-cups
- id: halfhalf-1
  category: carton
  position: [-0.179, 0.186, 0.1]
  contents: half-and-half
- id: mug-red
  category: mug
  position: [0.003, 0.186, 0.05]
  color: red
  state: dirty
- id: mug-blue
  category: mug
  position: [0.145, 0.171, 0.05]
  color: blue
  state: clean
- id: mug-white
  category: mug
  position: [0.339, 0.214, 0.05]
  color: white
  state: clean
- id: coke-1
  category: bottle
  position: [0.472, 0.207, 0.12]
  brand: coke
- id: donuts-1
  category: plate
  position: [-0.493, 0.394, 0.01]
  contents: donuts
  kind: glazed
- id: banana-1
  category: banana
  position: [-0.317, 0.41, 0.04]
- id: papertowel-1
  category: paper towel
  position: [-0.149, 0.412, 0.04]
  kind: roll
