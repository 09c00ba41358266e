name: g4a-gym-bench
batch: "grounding-r4a"
description: >
  A bench in the gym changing room with a blue Gatorade, a can of Monster
  energy drink, a stainless steel bottle full of water, a protein bar, a
  towel, a pair of wireless earbuds in their little case, a padlock, a stick of
  Old Spice deodorant, a tube of Icy Hot and a banana.
requests:
  - text: I'm absolutely drenched in sweat
    kind: need
    targets: [towel-1, deodorant-1]
    why: the towel dries the sweat and the deodorant deals with the smell
  - text: get me a drink
    kind: category
    targets: [bottle-1, can-1, bottle-2]
  - text: something with electrolytes that won't have me buzzing on caffeine
    kind: combined
    targets: [bottle-1]
    why: Gatorade has electrolytes and no caffeine; Monster is full of caffeine and water has no electrolytes
  - text: anything to drink except the energy drink
    kind: negation
    targets: [bottle-1, bottle-2]
  - text: something with a good bit of potassium in it
    kind: property
    targets: [banana-1]
  - text: pass the Icy Hot, my calves are killing me
    kind: brand
    targets: [tube-1]
  - text: my earbuds are in that little case, grab them for me
    kind: reference
    targets: [earbuds-1]
  - text: I need something to lock my locker with
    kind: use
    targets: [lock-1]
objects:
  - id: bottle-1
    category: bottle
    brand: gatorade
    contents: sports drink
    color: blue
    position: [-0.60, 0.15, 0.10]
  - id: can-1
    category: can
    brand: monster
    contents: energy drink
    position: [-0.48, 0.15, 0.07]
  - id: bottle-2
    category: water bottle
    material: stainless steel
    contents: water
    position: [-0.36, 0.18, 0.12]
  - id: bar-1
    category: protein bar
    position: [-0.20, 0.10, 0.01]
  - id: towel-1
    category: towel
    position: [0.00, 0.20, 0.04]
  - id: case-1
    category: earbud case
    position: [0.15, 0.12, 0.02]
  - id: earbuds-1
    category: earbuds
    kind: wireless
    in: case-1
    position: [0.15, 0.12, 0.02]
  - id: lock-1
    category: padlock
    position: [0.28, 0.10, 0.02]
  - id: deodorant-1
    category: deodorant
    brand: old spice
    position: [0.40, 0.18, 0.06]
  - id: tube-1
    category: tube
    brand: icy hot
    contents: muscle rub
    position: [0.50, 0.15, 0.02]
  - id: banana-1
    category: banana
    position: [0.62, 0.12, 0.02]
