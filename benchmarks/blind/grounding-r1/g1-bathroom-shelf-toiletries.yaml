name: g1-bathroom-shelf-toiletries
batch: grounding-r1
description: >-
  Bathroom shelf: a tube of Colgate toothpaste, a blue toothbrush, a bar of Dove soap, a bottle
  of Head & Shoulders shampoo, a folded white towel, a stick of Old Spice deodorant and a
  box of Kleenex tissues.
requests:
- text: I need to brush my teeth
  targets: [colgate-1, toothbrush-1]
  kind: need
- text: the Dove
  targets: [dove-1]
  kind: brand
- text: something to dry my hands with
  targets: [towel-1]
  kind: use
  why: tissues would fall apart; most would bring the towel
- text: I've got a runny nose
  targets: [kleenex-1]
  kind: need
- text: some dental floss
  targets: []
  kind: category
objects:
- id: colgate-1
  category: tube
  position: [-0.474, 0.206, 0.02]
  brand: colgate
  contents: toothpaste
- id: toothbrush-1
  category: toothbrush
  position: [-0.321, 0.198, 0.04]
  color: blue
- id: dove-1
  category: soap
  position: [-0.154, 0.197, 0.04]
  brand: dove
  kind: bar
- id: shampoo-1
  category: bottle
  position: [-0.019, 0.18, 0.12]
  brand: head & shoulders
  contents: shampoo
- id: towel-1
  category: towel
  position: [0.151, 0.175, 0.04]
  color: white
  state: folded
- id: oldspice-1
  category: deodorant
  position: [0.33, 0.204, 0.04]
  brand: old spice
  kind: stick
- id: kleenex-1
  category: box
  position: [0.487, 0.205, 0.07]
  brand: kleenex
  contents: tissues
