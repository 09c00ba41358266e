name: g4b-gaming-desk
batch: "grounding-r4b"
description: >
  A gaming desk. There is a black Xbox controller, a white PlayStation
  controller, a Razer headset, a keyboard, a mouse, an unopened can of Monster
  Energy, an open can of Mountain Dew, a bag of Doritos, a bottle of water, a
  microfiber cloth, a pack of Duracell AA batteries, and a bottle of Visine eye
  drops.
requests:
  - text: "My eyes are so dry from staring at the screen all night."
    kind: need
    targets: [bottle-2]
  - text: "Which of these is full of sugar?"
    kind: property
    targets: [can-1, can-2]
    why: "Monster and Mountain Dew are sugary; Doritos are savoury."
  - text: "Toss me the Doritos."
    kind: brand
    targets: [bag-1]
  - text: "A controller, not the Xbox one."
    kind: negation
    targets: [controller-2]
  - text: "Something to wipe the cheese dust off my monitor."
    kind: use
    targets: [cloth-1]
  - text: "The drink I already opened, pass it."
    kind: reference
    targets: [can-2]
  - text: "A caffeinated drink that isn't fizzy."
    kind: combined
    targets: []
    why: "Both caffeinated drinks, Monster and Mountain Dew, are carbonated."
  - text: "Monster or Mountain Dew, doesn't matter which."
    kind: alternative
    targets: [can-1, can-2]
objects:
  - id: controller-1
    category: game controller
    brand: xbox
    color: black
    position: [-0.30, 0.15, 0.03]
  - id: controller-2
    category: game controller
    brand: playstation
    color: white
    position: [-0.15, 0.15, 0.03]
  - id: headset-1
    category: headset
    brand: razer
    position: [0.40, 0.50, 0.05]
  - id: keyboard-1
    category: keyboard
    position: [0.00, 0.30, 0.02]
  - id: mouse-1
    category: mouse
    position: [0.30, 0.25, 0.02]
  - id: can-1
    category: can
    contents: energy drink
    brand: monster
    state: unopened
    position: [-0.45, 0.45, 0.08]
  - id: can-2
    category: can
    contents: soda
    brand: mountain dew
    state: open
    position: [0.45, 0.20, 0.06]
  - id: bag-1
    category: bag
    contents: chips
    brand: doritos
    position: [-0.35, 0.30, 0.04]
  - id: bottle-1
    category: bottle
    contents: water
    position: [0.50, 0.40, 0.11]
  - id: cloth-1
    category: microfiber cloth
    position: [0.10, 0.10, 0.01]
  - id: batteries-1
    category: battery pack
    brand: duracell
    size: AA
    position: [0.20, 0.55, 0.01]
  - id: bottle-2
    category: bottle
    contents: eye drops
    brand: visine
    position: [-0.05, 0.55, 0.03]
