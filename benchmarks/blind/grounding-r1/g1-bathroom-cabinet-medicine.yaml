name: g1-bathroom-cabinet-medicine
batch: grounding-r1
description: >-
  Medicine shelf in the bathroom: a bottle of Advil, a box of Claritin, a pink bottle of Pepto-Bismol,
  a box of Sudafed, a bottle of NyQuil, a roll of Tums, a jar of Vicks VapoRub and a box of
  Q-tips cotton swabs.
requests:
- text: my stomach is really upset
  targets: [pepto-1, tums-1]
  kind: need
- text: my nose is completely stuffed up
  targets: [sudafed-1, vicks-1]
  kind: need
  why: >-
    decongestants; NyQuil is a general night-time cold medicine and could be argued either
    way
- text: my allergies are acting up
  targets: [claritin-1]
  kind: need
- text: the pink bottle
  targets: [pepto-1]
  kind: combined
- text: the Tums or the Pepto
  targets: [tums-1, pepto-1]
  kind: alternative
objects:
- id: advil-1
  category: bottle
  position: [-0.478, 0.2, 0.12]
  brand: advil
  contents: ibuprofen
- id: claritin-1
  category: box
  position: [-0.324, 0.197, 0.07]
  brand: claritin
  contents: allergy tablets
- id: pepto-1
  category: bottle
  position: [-0.162, 0.185, 0.12]
  brand: pepto-bismol
  color: pink
- id: sudafed-1
  category: box
  position: [0.014, 0.208, 0.07]
  brand: sudafed
  contents: decongestant tablets
- id: nyquil-1
  category: bottle
  position: [0.153, 0.208, 0.12]
  brand: nyquil
  contents: cold medicine
- id: tums-1
  category: roll
  position: [0.324, 0.173, 0.04]
  brand: tums
  contents: antacid tablets
- id: vicks-1
  category: jar
  position: [0.493, 0.226, 0.06]
  brand: vicks
  contents: vaporub
- id: qtips-1
  category: box
  position: [-0.49, 0.398, 0.07]
  brand: q-tips
  contents: cotton swabs
