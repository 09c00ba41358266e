name: g5a-nursery-changing-table
batch: "grounding-r5a"
description: >
  On the nursery changing table there is a pack of Pampers diapers, a tub of
  Huggies baby wipes, a tube of Desitin diaper cream, a baby bottle of warm
  formula, a blue pacifier, a teddy bear, a yellow rattle, a bottle of
  Johnson's baby lotion, a burp cloth, a digital thermometer, and a folded
  pink onesie.
requests:
  - text: "She's been fussing, I think she's hungry."
    kind: need
    targets: [bottle-1]
  - text: "Grab me the Desitin, quick."
    kind: brand
    targets: [tube-1]
  - text: "I need something to wipe his bottom."
    kind: use
    targets: [wipes-1]
  - text: "Hand me something soft for her to cuddle or lie on."
    kind: property
    targets: [bear-1, cloth-1, onesie-1]
    why: The teddy bear is best, but the burp cloth and onesie are soft fabric too.
  - text: "He just spat up all over that cloth, pass it here so I can wash it."
    kind: reference
    targets: [cloth-1]
  - text: "A toy, but not the bear."
    kind: negation
    targets: [rattle-1]
    why: The rattle is the other toy; a pacifier is not really a toy.
  - text: "The yellow thing that makes a noise."
    kind: combined
    targets: [rattle-1]
  - text: "Lotion or diaper cream, whichever you reach first."
    kind: alternative
    targets: [bottle-2, tube-1]
objects:
  - id: pack-1
    category: diaper pack
    brand: pampers
    position: [-0.50, 0.50, 0.12]
  - id: wipes-1
    category: baby wipes
    brand: huggies
    position: [-0.35, 0.40, 0.05]
  - id: tube-1
    category: tube
    brand: desitin
    contents: diaper cream
    position: [-0.25, 0.30, 0.02]
  - id: bottle-1
    category: baby bottle
    contents: formula
    state: warm
    position: [-0.15, 0.45, 0.08]
  - id: pacifier-1
    category: pacifier
    color: blue
    position: [0.00, 0.25, 0.01]
  - id: bear-1
    category: teddy bear
    position: [0.45, 0.60, 0.12]
  - id: rattle-1
    category: rattle
    color: yellow
    position: [0.10, 0.30, 0.02]
  - id: bottle-2
    category: bottle
    brand: johnson's
    contents: baby lotion
    position: [-0.05, 0.55, 0.08]
  - id: cloth-1
    category: burp cloth
    position: [0.25, 0.20, 0.01]
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.15, 0.50, 0.01]
  - id: onesie-1
    category: onesie
    color: pink
    state: folded
    position: [0.40, 0.35, 0.02]
