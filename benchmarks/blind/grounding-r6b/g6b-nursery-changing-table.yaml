name: g6b-nursery-changing-table
batch: "grounding-r6b"
description: >
  On the changing table in the nursery: a pack of Pampers diapers, a tub of
  Huggies wipes, a tube of Desitin diaper cream, a baby bottle of warm formula,
  a blue pacifier the baby just spat out, a green teething ring chilled from
  the fridge, a yellow rattle, a bottle of Johnson's baby shampoo, a folded
  white onesie, a baby thermometer and a stuffed bunny.
requests:
  - text: "She's teething and keeps gnawing on her fist."
    kind: need
    targets: [ring-1, pacifier-1]
    why: The chilled teething ring is the obvious choice; a pacifier also gives her something to chew on.
  - text: "Pass me the Desitin, he's got a rash coming up."
    kind: brand
    targets: [tube-1]
  - text: "Which one's the warm one?"
    kind: property
    targets: [bottle-1]
  - text: "Give her a toy to hold on to."
    kind: category
    targets: [rattle-1, bunny-1, ring-1]
    why: The rattle and bunny are toys; a teething ring is a teething toy.
  - text: "Something to take her temperature with."
    kind: use
    targets: [thermometer-1]
  - text: "A clean outfit, anything but the white one."
    kind: negation
    targets: []
    why: The only piece of clothing is the white onesie.
  - text: "Give me the thing he just spat out."
    kind: reference
    targets: [pacifier-1]
  - text: "The Pampers or the Huggies, quick, he's leaking!"
    kind: alternative
    targets: [pack-1, tub-1]
objects:
  - id: pack-1
    category: pack
    brand: pampers
    contents: diapers
    position: [-0.40, 0.40, 0.10]
  - id: tub-1
    category: tub
    brand: huggies
    contents: wipes
    position: [-0.25, 0.35, 0.05]
  - id: tube-1
    category: tube
    brand: desitin
    contents: diaper cream
    position: [-0.12, 0.20, 0.02]
  - id: bottle-1
    category: baby bottle
    contents: formula
    state: warm
    position: [0.00, 0.35, 0.08]
  - id: pacifier-1
    category: pacifier
    color: blue
    position: [0.08, 0.12, 0.01]
  - id: ring-1
    category: teething ring
    color: green
    state: cold
    position: [0.15, 0.15, 0.01]
  - id: rattle-1
    category: rattle
    color: yellow
    position: [0.22, 0.10, 0.02]
  - id: bottle-2
    category: bottle
    brand: "johnson's"
    contents: baby shampoo
    position: [0.30, 0.40, 0.09]
  - id: onesie-1
    category: onesie
    color: white
    state: folded
    position: [0.40, 0.25, 0.02]
  - id: thermometer-1
    category: thermometer
    position: [0.35, 0.10, 0.01]
  - id: bunny-1
    category: stuffed bunny
    position: [0.50, 0.45, 0.08]
