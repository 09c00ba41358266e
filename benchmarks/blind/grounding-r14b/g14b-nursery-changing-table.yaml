name: g14b-nursery-changing-table
batch: "grounding-r14b"
description: >
  A nursery changing table with a pack of Pampers diapers, a pack of Huggies
  baby wipes, a tube of Sudocrem, a baby bottle of warm milk, a pacifier, a
  rattle, a soft brown teddy bear, a bottle of baby lotion, and a soft baby
  hairbrush.
requests:
  - text: "She's starving, poor thing."
    kind: need
    targets: [baby-bottle-1]
  - text: "Ugh, what a mess down there. What do I wipe him with?"
    kind: use
    targets: [pack-2]
  - text: "Hand me the Sudocrem."
    kind: brand
    targets: [cream-1]
  - text: "Give me one of her toys."
    kind: category
    targets: [rattle-1, teddy-bear-1]
  - text: "Anything here I could take her temperature with?"
    kind: use
    targets: []
    why: "There is no thermometer on the changing table."
  - text: "A toy, but not the one that rattles."
    kind: negation
    targets: [teddy-bear-1]
  - text: "The dummy or the bottle, whichever you can reach."
    kind: alternative
    targets: [pacifier-1, baby-bottle-1]
    why: "A dummy is a pacifier."
  - text: "He's soaked through again. Pass me one of those, quick."
    kind: reference
    targets: [pack-1]
    why: "A soaked baby needs a fresh diaper."
objects:
  - id: pack-1
    category: pack
    brand: pampers
    contents: diapers
    position: [-0.40, 0.45, 0.10]
  - id: pack-2
    category: pack
    brand: huggies
    contents: baby wipes
    position: [-0.25, 0.40, 0.04]
  - id: cream-1
    category: diaper cream
    brand: sudocrem
    position: [-0.12, 0.30, 0.02]
  - id: baby-bottle-1
    category: baby bottle
    contents: milk
    state: warm
    position: [0.00, 0.45, 0.08]
  - id: pacifier-1
    category: pacifier
    position: [0.10, 0.25, 0.01]
  - id: rattle-1
    category: rattle
    position: [0.20, 0.30, 0.02]
  - id: teddy-bear-1
    category: teddy bear
    color: brown
    texture: soft
    position: [0.35, 0.45, 0.10]
  - id: bottle-1
    category: bottle
    contents: baby lotion
    position: [-0.05, 0.55, 0.08]
  - id: hairbrush-1
    category: hairbrush
    texture: soft
    position: [0.30, 0.20, 0.02]
