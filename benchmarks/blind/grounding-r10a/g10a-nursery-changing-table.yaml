name: g10a-nursery-changing-table
batch: "grounding-r10a"
description: >
  On the nursery changing table: two Pampers diapers, a pack of Huggies wipes,
  a tube of Desitin diaper cream, a baby bottle of warm milk, an empty baby
  bottle, a pacifier, a soft teddy bear, a rattle, a baby thermometer, and a
  bottle of Johnson's baby shampoo.
requests:
  - text: She's fussing. I think she's hungry.
    kind: need
    targets: [bottle-1]
  - text: Hand me a Pampers.
    kind: brand
    targets: [diaper-1, diaper-2]
  - text: Grab her a toy, would you?
    kind: category
    targets: [bear-1, rattle-1]
  - text: A baby bottle, not the one with milk, I need to fill it.
    kind: negation
    targets: [bottle-2]
  - text: Something soft for him to cuddle.
    kind: property
    targets: [bear-1]
  - text: His bottom's all red. Pass me that cream.
    kind: reference
    targets: [tube-1]
  - text: The rattle or the pacifier, whatever calms him down.
    kind: alternative
    targets: [rattle-1, pacifier-1]
  - text: Something to clean her up with that isn't shampoo.
    kind: combined
    targets: [wipes-1]
objects:
  - id: diaper-1
    category: diaper
    brand: pampers
    position: [-0.45, 0.40, 0.02]
  - id: diaper-2
    category: diaper
    brand: pampers
    position: [-0.45, 0.40, 0.05]
    rests_on: diaper-1
  - id: wipes-1
    category: wipes
    brand: huggies
    position: [-0.30, 0.30, 0.03]
  - id: tube-1
    category: tube
    brand: desitin
    contents: diaper cream
    position: [-0.18, 0.25, 0.02]
  - id: bottle-1
    category: baby bottle
    contents: milk
    temperature: warm
    position: [-0.05, 0.45, 0.08]
  - id: bottle-2
    category: baby bottle
    state: empty
    position: [0.03, 0.45, 0.08]
  - id: pacifier-1
    category: pacifier
    position: [0.12, 0.20, 0.01]
  - id: bear-1
    category: teddy bear
    texture: soft
    position: [0.25, 0.50, 0.10]
  - id: rattle-1
    category: rattle
    position: [0.30, 0.22, 0.02]
  - id: thermometer-1
    category: thermometer
    position: [0.40, 0.18, 0.01]
  - id: bottle-3
    category: bottle
    brand: "johnson's"
    contents: baby shampoo
    position: [0.50, 0.40, 0.09]
