name: g5b-changing-table
batch: "grounding-r5b"
description: >
  A baby changing table with a stack of three Pampers diapers, a pack of
  Huggies baby wipes, a tube of Desitin diaper cream, a bottle of Johnson's
  baby powder, a pink pacifier, a blue pacifier, a baby bottle of warm milk,
  a rattle, a folded burp cloth, a digital thermometer, and a bottle of
  infant Tylenol.
requests:
  - text: "Quick, hand me a diaper!"
    kind: category
    targets: [diaper-1, diaper-2, diaper-3]
  - text: "Where are the Huggies? I need them."
    kind: brand
    targets: [wipes-1]
    why: "The Huggies on the table are the wipes; the diapers are Pampers."
  - text: "Something warm for him to drink."
    kind: combined
    targets: [bottle-2]
  - text: "Her bottom's all red and irritated again."
    kind: need
    targets: [tube-1]
    why: "Desitin is the diaper-rash cream."
  - text: "Not the pink pacifier, the other one."
    kind: negation
    targets: [pacifier-2]
  - text: "That noisy thing he keeps chucking on the floor, give it back to him."
    kind: reference
    targets: [rattle-1]
  - text: "Something I can take her temperature with."
    kind: use
    targets: [thermometer-1]
  - text: "The burp cloth or a wipe, she just spat up everywhere."
    kind: alternative
    targets: [cloth-1, wipes-1]
objects:
  - id: diaper-1
    category: diaper
    brand: pampers
    position: [-0.35, 0.40, 0.01]
  - id: diaper-2
    category: diaper
    brand: pampers
    position: [-0.35, 0.40, 0.03]
    rests_on: diaper-1
  - id: diaper-3
    category: diaper
    brand: pampers
    position: [-0.35, 0.40, 0.05]
    rests_on: diaper-2
  - id: wipes-1
    category: wipes
    brand: huggies
    position: [-0.15, 0.30, 0.03]
  - id: tube-1
    category: tube
    contents: diaper cream
    brand: desitin
    position: [0.05, 0.20, 0.015]
  - id: bottle-1
    category: bottle
    contents: baby powder
    brand: "johnson's"
    position: [0.15, 0.45, 0.08]
  - id: pacifier-1
    category: pacifier
    color: pink
    position: [0.25, 0.15, 0.01]
  - id: pacifier-2
    category: pacifier
    color: blue
    position: [0.32, 0.18, 0.01]
  - id: bottle-2
    category: baby bottle
    contents: milk
    state: warm
    position: [0.40, 0.40, 0.08]
  - id: rattle-1
    category: rattle
    position: [0.20, 0.60, 0.02]
  - id: cloth-1
    category: burp cloth
    state: folded
    position: [-0.05, 0.55, 0.01]
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.10, 0.10, 0.01]
  - id: bottle-3
    category: bottle
    contents: acetaminophen
    brand: tylenol
    kind: infant
    position: [-0.25, 0.60, 0.05]
