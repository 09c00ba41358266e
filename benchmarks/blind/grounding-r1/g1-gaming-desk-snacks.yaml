name: g1-gaming-desk-snacks
batch: grounding-r1
description: >-
  Gaming desk: a can of Red Bull, a green can of Monster Energy, a can of Mountain Dew, a
  bag of Cheetos, a KitKat bar, a Snickers bar, a wireless mouse, a game controller and a
  half-empty bottle of Dasani water.
requests:
- text: an energy drink
  targets: [redbull-1, monster-1]
  kind: category
  why: Mountain Dew is a soda, not an energy drink
- text: I'm falling asleep here, I need a pick-me-up
  targets: [redbull-1, monster-1, dew-1]
  kind: need
  why: the caffeinated drinks
- text: a chocolate bar without nuts
  targets: [kitkat-1]
  kind: combined
  why: Snickers has peanuts
- text: a diet soda
  targets: []
  kind: combined
  why: all the sodas here are regular
- text: pass me that half-empty one
  targets: [dasani-1]
  kind: reference
objects:
- id: redbull-1
  category: can
  position: [-0.499, 0.177, 0.06]
  brand: red bull
- id: monster-1
  category: can
  position: [-0.332, 0.218, 0.06]
  brand: monster
  color: green
- id: dew-1
  category: can
  position: [-0.175, 0.172, 0.06]
  brand: mountain dew
- id: cheetos-1
  category: bag
  position: [0.006, 0.199, 0.09]
  brand: cheetos
- id: kitkat-1
  category: chocolate bar
  position: [0.157, 0.224, 0.04]
  brand: kitkat
- id: snickers-1
  category: chocolate bar
  position: [0.327, 0.216, 0.04]
  brand: snickers
- id: mouse-1
  category: mouse
  position: [0.479, 0.175, 0.04]
  kind: wireless
- id: controller-1
  category: game controller
  position: [-0.476, 0.402, 0.04]
- id: dasani-1
  category: bottle
  position: [-0.318, 0.415, 0.12]
  brand: dasani
  contents: water
  state: half-empty
