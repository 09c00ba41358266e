name: g4a-nursery-changing-table
batch: "grounding-r4a"
description: >
  A changing table in the nursery with a pack of Pampers diapers, a tub of
  baby wipes, a tube of Desitin diaper cream, a bottle of baby lotion, a baby
  bottle of warm milk, a pacifier the baby just spat out, a soft rattle, a
  small stuffed bunny, a folded muslin cloth and a baby thermometer.
requests:
  - text: she's getting hungry, I can tell
    kind: need
    targets: [bottle-2]
  - text: hand me something soft
    kind: property
    targets: [toy-1, cloth-1, rattle-1]
    why: the bunny and the muslin are soft and the rattle is described as soft
  - text: pass me one of her toys
    kind: category
    targets: [rattle-1, toy-1]
    why: a pacifier is not a toy
  - text: she's got a rash again, pass the Desitin
    kind: brand
    targets: [tube-1]
  - text: I want to check whether she's running a fever
    kind: use
    targets: [thermometer-1]
  - text: she wants the one she just spat out back
    kind: reference
    targets: [pacifier-1]
  - text: a cream or lotion, but not the rash one
    kind: negation
    targets: [bottle-1]
  - text: wipes or the muslin, I need to clean her face
    kind: alternative
    targets: [tub-1, cloth-1]
objects:
  - id: pack-1
    category: pack
    brand: pampers
    contents: diapers
    position: [-0.40, 0.40, 0.10]
  - id: tub-1
    category: tub
    contents: baby wipes
    position: [-0.20, 0.35, 0.05]
  - id: tube-1
    category: tube
    brand: desitin
    contents: diaper cream
    position: [-0.05, 0.30, 0.02]
  - id: bottle-1
    category: bottle
    contents: baby lotion
    position: [0.05, 0.40, 0.08]
  - id: bottle-2
    category: baby bottle
    contents: milk
    state: warm
    position: [0.20, 0.38, 0.08]
  - id: pacifier-1
    category: pacifier
    position: [0.10, 0.15, 0.01]
  - id: rattle-1
    category: rattle
    texture: soft
    position: [0.30, 0.20, 0.03]
  - id: toy-1
    category: stuffed animal
    kind: bunny
    position: [0.40, 0.30, 0.06]
  - id: cloth-1
    category: muslin cloth
    state: folded
    position: [-0.30, 0.15, 0.01]
  - id: thermometer-1
    category: thermometer
    position: [0.45, 0.10, 0.01]
