name: g8b-nursery-changing-table
batch: "grounding-r8b"
description: >
  A nursery changing table with a package of Pampers diapers, a package of
  Huggies baby wipes, a tube of Desitin rash cream, a baby bottle of warm milk
  and an empty baby bottle, a blue pacifier that fell on the floor earlier, a
  yellow rattle, a brown teddy bear, a bottle of Johnson's baby powder, a
  thermometer, a clean white onesie and a pink blanket.
requests:
  - text: "She's fussing, I think she's hungry again."
    kind: need
    targets: [bottle-1]
  - text: "Something she can play with."
    kind: category
    targets: [rattle-1, teddy-1]
  - text: "A baby bottle, not the one with milk."
    kind: negation
    targets: [bottle-2]
  - text: "Something to take his temperature with."
    kind: use
    targets: [thermometer-1]
  - text: "The Huggies or the Pampers, either."
    kind: alternative
    targets: [package-2, package-1]
  - text: "Something soft to tuck next to her."
    kind: property
    targets: [teddy-1, onesie-1, blanket-1]
  - text: "That pacifier went on the floor, give it to me so I can rinse it."
    kind: reference
    targets: [pacifier-1]
  - text: "Where's the Desitin?"
    kind: brand
    targets: [tube-1]
objects:
  - id: package-1
    category: package
    brand: pampers
    contents: diapers
    position: [-0.45, 0.40, 0.10]
  - id: package-2
    category: package
    brand: huggies
    contents: baby wipes
    position: [-0.30, 0.40, 0.04]
  - id: tube-1
    category: tube
    brand: desitin
    contents: rash cream
    position: [-0.20, 0.30, 0.02]
  - id: bottle-1
    category: baby bottle
    contents: milk
    state: warm
    position: [-0.05, 0.35, 0.08]
  - id: bottle-2
    category: baby bottle
    state: empty
    position: [0.02, 0.35, 0.08]
  - id: pacifier-1
    category: pacifier
    color: blue
    position: [0.10, 0.20, 0.01]
  - id: rattle-1
    category: rattle
    color: yellow
    position: [0.18, 0.22, 0.02]
  - id: teddy-1
    category: teddy bear
    color: brown
    position: [0.35, 0.45, 0.10]
  - id: bottle-3
    category: bottle
    brand: johnson's
    contents: baby powder
    position: [0.45, 0.40, 0.08]
  - id: thermometer-1
    category: thermometer
    position: [0.25, 0.10, 0.01]
  - id: onesie-1
    category: onesie
    color: white
    state: clean
    position: [0.00, 0.10, 0.01]
  - id: blanket-1
    category: blanket
    color: pink
    position: [-0.30, 0.10, 0.02]
