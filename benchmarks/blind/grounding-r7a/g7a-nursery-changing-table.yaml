name: g7a-nursery-changing-table
batch: "grounding-r7a"
description: >
  A changing table in a nursery. There is a pack of Pampers diapers, a box of
  Huggies wipes, a tube of Desitin diaper cream, a baby bottle of warm formula,
  a green pacifier, a blue pacifier, a rattle, a bottle of Johnson's baby
  lotion, a digital thermometer, a folded yellow fleece blanket and a small
  teddy bear.
requests:
  - kind: brand
    text: hand me the Desitin, quick
    targets: [tube-1]
  - kind: need
    text: she's fussing, I think she's hungry
    targets: [bottle-1]
  - kind: negation
    text: a pacifier, but not the green one
    targets: [pacifier-2]
  - kind: category
    text: give me one of his toys
    targets: [rattle-1, teddy-1]
  - kind: property
    text: something soft to put next to her
    targets: [blanket-1, teddy-1]
    why: The fleece blanket and the teddy bear are the soft things.
  - kind: use
    text: I want to see if he's running a fever
    targets: [thermometer-1]
  - kind: reference
    text: those wipes over there, can you pass them?
    targets: [box-1]
  - kind: alternative
    text: the Pampers or the Huggies, either one
    targets: [pack-1, box-1]
objects:
  - id: pack-1
    category: diapers
    brand: pampers
    position: [-0.45, 0.45, 0.10]
  - id: box-1
    category: wipes
    brand: huggies
    position: [-0.25, 0.40, 0.04]
  - id: tube-1
    category: diaper cream
    brand: desitin
    position: [-0.10, 0.25, 0.02]
  - id: bottle-1
    category: baby bottle
    contents: formula
    state: warm
    position: [0.05, 0.45, 0.08]
  - id: pacifier-1
    category: pacifier
    color: green
    position: [0.15, 0.15, 0.01]
  - id: pacifier-2
    category: pacifier
    color: blue
    position: [0.22, 0.18, 0.01]
  - id: rattle-1
    category: rattle
    position: [0.30, 0.30, 0.02]
  - id: bottle-2
    category: lotion
    brand: johnson's
    position: [0.40, 0.50, 0.08]
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.50, 0.20, 0.01]
  - id: blanket-1
    category: blanket
    material: fleece
    color: yellow
    state: folded
    position: [-0.35, 0.15, 0.03]
  - id: teddy-1
    category: teddy bear
    position: [0.55, 0.45, 0.08]
