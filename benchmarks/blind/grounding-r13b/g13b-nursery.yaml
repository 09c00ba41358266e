name: g13b-nursery
batch: "grounding-r13b"
description: >
  A nursery changing table holds a pack of Pampers diapers, a tub of Huggies
  baby wipes, a tube of Desitin diaper rash cream, a baby bottle of formula
  that was just warmed, a pacifier, a rattle, a stuffed teddy bear, a bottle
  of Johnson's baby shampoo, a folded burp cloth, and a baby thermometer.
requests:
  - text: "She feels warm to me, I want to check."
    kind: need
    targets: [thermometer-1]
  - text: "Get me a Pampers, quick."
    kind: brand
    targets: [pack-1]
  - text: "Hand me one of her toys."
    kind: category
    targets: [rattle-1, bear-1]
    why: "A pacifier is not a toy."
  - text: "What can I wash her hair with?"
    kind: use
    targets: [bottle-2]
  - text: "Something for his bottom, but not the cream."
    kind: negation
    targets: [pack-1, tub-1]
    why: "Diapers and wipes both go on a baby's bottom."
  - text: "The bottle I just warmed up, please."
    kind: reference
    targets: [bottle-1]
  - text: "A toy that's soft enough to cuddle."
    kind: combined
    targets: [bear-1]
  - text: "Either the swaddle or the sleep sack."
    kind: alternative
    targets: []
    why: "Neither a swaddle nor a sleep sack is on the table."
objects:
  - id: pack-1
    category: pack
    brand: pampers
    contents: diapers
    position: [-0.45, 0.40, 0.10]
  - id: tub-1
    category: tub
    brand: huggies
    contents: baby wipes
    position: [-0.30, 0.35, 0.05]
  - id: cream-1
    category: diaper cream
    brand: desitin
    position: [-0.20, 0.20, 0.02]
  - id: bottle-1
    category: baby bottle
    contents: formula
    state: warm
    position: [-0.05, 0.30, 0.08]
  - id: pacifier-1
    category: pacifier
    position: [0.05, 0.15, 0.01]
  - id: rattle-1
    category: rattle
    position: [0.15, 0.18, 0.02]
  - id: bear-1
    category: teddy bear
    material: plush
    position: [0.30, 0.45, 0.10]
  - id: bottle-2
    category: bottle
    brand: "johnson's"
    contents: baby shampoo
    position: [0.40, 0.30, 0.09]
  - id: cloth-1
    category: burp cloth
    state: folded
    position: [0.45, 0.12, 0.01]
  - id: thermometer-1
    category: thermometer
    position: [0.55, 0.20, 0.01]
