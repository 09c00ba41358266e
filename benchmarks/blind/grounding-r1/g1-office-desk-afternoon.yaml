name: g1-office-desk-afternoon
batch: grounding-r1
description: >-
  Office desk in the afternoon. A closed laptop sits in the middle with a blue Post-it stuck
  on its lid, and right next to the laptop is a mug of steaming coffee. Further away on the
  desk are a can of Diet Coke, a bottle of Advil, a pair of scissors, a roll of Scotch tape,
  a yellow highlighter and a black Pilot G2 pen.
requests:
- text: the one next to the laptop
  targets: [coffee-1]
  kind: reference
  why: the Post-it is on the laptop, not next to it
- text: something with caffeine
  targets: [coffee-1, dietcoke-1]
  kind: property
- text: something to highlight this line
  targets: [highlighter-1]
  kind: use
- text: I've got a splitting headache
  targets: [advil-1]
  kind: need
- text: a pen or a highlighter
  targets: [pilot-1, highlighter-1]
  kind: alternative
objects:
- id: laptop-1
  category: laptop
  position: [0.0, 0.45, 0.01]
  state: closed
- id: postit-1
  category: sticky note
  position: [0.05, 0.48, 0.025]
  rests_on: laptop-1
  color: blue
  brand: post-it
- id: coffee-1
  category: mug
  position: [0.27, 0.42, 0.05]
  contents: coffee
  temperature: hot
- id: dietcoke-1
  category: can
  position: [-0.48, 0.55, 0.06]
  brand: diet coke
- id: advil-1
  category: bottle
  position: [-0.45, 0.2, 0.05]
  brand: advil
  contents: ibuprofen
- id: scissors-1
  category: scissors
  position: [-0.25, 0.2, 0.005]
- id: scotch-1
  category: tape
  position: [0.48, 0.6, 0.03]
  brand: scotch
- id: highlighter-1
  category: highlighter
  position: [0.35, 0.15, 0.01]
  color: yellow
- id: pilot-1
  category: pen
  position: [0.48, 0.2, 0.01]
  brand: pilot
  color: black
  model: g2
