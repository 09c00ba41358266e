name: g1-dining-table-condiments
batch: grounding-r1
description: >-
  The dining table is set for dinner. There is a bottle of Heinz ketchup, a bottle of Tabasco
  sauce, a squeeze bottle of French's yellow mustard, a salt shaker, a pepper grinder, a bottle
  of Huy Fong sriracha, a bowl of fries in the middle, and a glass of water beside the fries.
requests:
- text: something with a kick
  targets: [tabasco-1, sriracha-1]
  kind: property
  why: the hot sauces; French's yellow mustard and ground pepper are mild
- text: pass me the Tabasco
  targets: [tabasco-1]
  kind: brand
- text: the red sauce that isn't spicy
  targets: [heinz-1]
  kind: combined
- text: ketchup or mustard
  targets: [heinz-1, frenchs-1]
  kind: alternative
- text: the one beside the fries
  targets: [glass-1]
  kind: reference
objects:
- id: heinz-1
  category: bottle
  position: [-0.45, 0.55, 0.1]
  brand: heinz
  contents: ketchup
  color: red
- id: tabasco-1
  category: bottle
  position: [-0.3, 0.6, 0.06]
  brand: tabasco
  contents: hot sauce
  color: red
- id: frenchs-1
  category: bottle
  position: [-0.15, 0.6, 0.09]
  brand: french's
  contents: mustard
  color: yellow
- id: salt-1
  category: salt shaker
  position: [0.3, 0.6, 0.04]
- id: pepper-1
  category: pepper grinder
  position: [0.42, 0.6, 0.08]
- id: sriracha-1
  category: bottle
  position: [0.45, 0.35, 0.1]
  brand: huy fong
  contents: hot sauce
  kind: sriracha
  color: red
- id: fries-1
  category: bowl
  position: [0.0, 0.35, 0.04]
  contents: fries
- id: glass-1
  category: glass
  position: [0.14, 0.3, 0.06]
  contents: water
