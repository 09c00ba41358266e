name: g1-homework-desk
batch: grounding-r1
description: >-
  A kid's homework desk: a math textbook, a spiral notebook, a yellow Ticonderoga pencil,
  a pink eraser, a Texas Instruments calculator, a 30 cm ruler, a protractor, a pack of Crayola
  markers and a glass of milk.
requests:
- text: something to rub this out
  targets: [eraser-1]
  kind: use
  why: the Ticonderoga has an eraser tip but most would hand over the eraser
- text: I need to do these long sums
  targets: [calculator-1]
  kind: need
- text: the Ticonderoga
  targets: [pencil-1]
  kind: brand
- text: something to measure an angle
  targets: [protractor-1]
  kind: use
- text: a marker or a pencil
  targets: [markers-1, pencil-1]
  kind: alternative
objects:
- id: textbook-1
  category: textbook
  position: [-0.479, 0.219, 0.04]
  subject: math
- id: notebook-1
  category: notebook
  position: [-0.329, 0.196, 0.04]
  kind: spiral
- id: pencil-1
  category: pencil
  position: [-0.171, 0.226, 0.01]
  brand: ticonderoga
  color: yellow
- id: eraser-1
  category: eraser
  position: [0.018, 0.208, 0.04]
  color: pink
- id: calculator-1
  category: calculator
  position: [0.144, 0.229, 0.04]
  brand: texas instruments
- id: ruler-1
  category: ruler
  position: [0.312, 0.2, 0.04]
  length: 30 cm
- id: protractor-1
  category: protractor
  position: [0.499, 0.199, 0.04]
- id: markers-1
  category: pack
  position: [-0.495, 0.41, 0.04]
  brand: crayola
  contents: markers
- id: milk-1
  category: glass
  position: [-0.305, 0.371, 0.06]
  contents: milk
