name: g1-first-aid-table
batch: grounding-r1
description: >-
  First-aid table: a box of Band-Aid bandages, a bottle of Advil, a bottle of Tylenol, a tube
  of Neosporin ointment, a roll of white medical tape, a pair of tweezers, an instant cold
  pack, a digital thermometer with a bottle of water standing next to it.
requests:
- text: I've got a headache
  targets: [advil-1, tylenol-1]
  kind: need
- text: I've got a splinter in my thumb
  targets: [tweezers-1]
  kind: need
- text: a painkiller that isn't Advil
  targets: [tylenol-1]
  kind: negation
- text: I cut my finger on a can lid
  targets: [bandaid-1, neosporin-1]
  kind: need
  why: bandages and ointment; the medical tape alone would not do
- text: the one next to the thermometer
  targets: [water-1]
  kind: reference
objects:
- id: bandaid-1
  category: box
  position: [-0.45, 0.35, 0.04]
  brand: band-aid
  contents: bandages
- id: advil-1
  category: bottle
  position: [-0.3, 0.5, 0.06]
  brand: advil
  contents: ibuprofen
- id: tylenol-1
  category: bottle
  position: [-0.15, 0.5, 0.06]
  brand: tylenol
  contents: acetaminophen
- id: neosporin-1
  category: tube
  position: [0.0, 0.3, 0.015]
  brand: neosporin
  contents: antibiotic ointment
- id: medtape-1
  category: tape
  position: [0.15, 0.35, 0.02]
  kind: medical
  color: white
- id: tweezers-1
  category: tweezers
  position: [0.3, 0.25, 0.005]
- id: coldpack-1
  category: cold pack
  position: [0.42, 0.5, 0.02]
  kind: instant
- id: thermometer-1
  category: thermometer
  position: [0.1, 0.6, 0.01]
  kind: digital
- id: water-1
  category: bottle
  position: [-0.05, 0.62, 0.12]
  contents: water
