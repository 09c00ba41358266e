name: g1-electronics-bench
batch: grounding-r1
description: >-
  Electronics bench: a soldering iron, a spool of solder, a Fluke multimeter, a pair of wire
  strippers, a pair of needle-nose pliers, a roll of black electrical tape, a 9-volt battery,
  a pack of Duracell AA batteries and a small flashlight.
requests:
- text: a battery
  targets: [battery-9v, duracell-1]
  kind: category
- text: something to check if this wire is live
  targets: [fluke-1]
  kind: use
- text: the Duracells
  targets: [duracell-1]
  kind: brand
- text: pliers or wire strippers
  targets: [pliers-1, strippers-1]
  kind: alternative
- text: a roll of duct tape
  targets: []
  kind: category
  why: electrical tape is not duct tape
objects:
- id: iron-1
  category: soldering iron
  position: [-0.499, 0.177, 0.04]
- id: solder-1
  category: spool
  position: [-0.308, 0.183, 0.04]
  contents: solder
- id: fluke-1
  category: multimeter
  position: [-0.16, 0.2, 0.04]
  brand: fluke
- id: strippers-1
  category: wire strippers
  position: [-0.015, 0.208, 0.04]
- id: pliers-1
  category: pliers
  position: [0.141, 0.215, 0.04]
  kind: needle-nose
- id: etape-1
  category: tape
  position: [0.332, 0.185, 0.03]
  kind: electrical
  color: black
- id: battery-9v
  category: battery
  position: [0.476, 0.178, 0.04]
  kind: 9-volt
- id: duracell-1
  category: pack
  position: [-0.495, 0.398, 0.04]
  brand: duracell
  contents: aa batteries
- id: flashlight-1
  category: flashlight
  position: [-0.307, 0.374, 0.04]
  size: small
