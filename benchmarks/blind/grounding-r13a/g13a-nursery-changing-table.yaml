name: g13a-nursery-changing-table
batch: "grounding-r13a"
description: >
  A changing table in the nursery with a pack of Pampers diapers, a tub of
  Huggies baby wipes, a tube of Desitin rash cream, a baby bottle of warm
  milk, a green pacifier and a pink pacifier, a stuffed bunny, a rattle, a
  bottle of Johnson's baby powder, a folded white onesie, a digital
  thermometer and a pair of baby nail clippers.
requests:
  - text: "Give me one of his toys to keep him busy while I change him."
    kind: category
    targets: [bunny-1, rattle-1]
  - text: "Hand me a Pampers, quick."
    kind: brand
    targets: [pack-1]
  - text: "Her bottom's all red and sore."
    kind: need
    targets: [tube-1]
    why: "Desitin is a diaper rash cream"
  - text: "A dummy — not the pink one."
    kind: negation
    targets: [pacifier-1]
    why: "dummy means pacifier"
  - text: "Pass me something soft."
    kind: property
    targets: [bunny-1, onesie-1]
  - text: "Did you heat that up already? Great, give it here."
    kind: reference
    targets: [bottle-1]
    why: "the only thing that has been warmed is the bottle of milk"
  - text: "I need to take his temperature."
    kind: use
    targets: [thermometer-1]
  - text: "The wipes or a washcloth, either one."
    kind: alternative
    targets: [tub-1]
objects:
  - id: pack-1
    category: pack
    brand: pampers
    contents: diapers
    position: [-0.45, 0.5, 0.1]
  - id: tub-1
    category: tub
    brand: huggies
    contents: baby wipes
    position: [-0.25, 0.45, 0.05]
  - id: tube-1
    category: tube
    brand: desitin
    contents: rash cream
    position: [-0.1, 0.35, 0.02]
  - id: bottle-1
    category: baby bottle
    contents: milk
    state: warm
    position: [0.05, 0.5, 0.08]
  - id: pacifier-1
    category: pacifier
    color: green
    position: [0.15, 0.25, 0.01]
  - id: pacifier-2
    category: pacifier
    color: pink
    position: [0.22, 0.27, 0.01]
  - id: bunny-1
    category: stuffed bunny
    position: [0.4, 0.6, 0.08]
  - id: rattle-1
    category: rattle
    position: [0.35, 0.35, 0.02]
  - id: bottle-2
    category: bottle
    brand: johnson's
    contents: baby powder
    position: [-0.3, 0.65, 0.08]
  - id: onesie-1
    category: onesie
    color: white
    state: folded
    position: [0.0, 0.2, 0.02]
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.5, 0.3, 0.01]
  - id: clippers-1
    category: nail clippers
    position: [0.55, 0.4, 0.01]
