name: g12a-nursery-changing-table
batch: "grounding-r12a"
description: >
  A changing table in a nursery: a pack of Pampers diapers, a pack of Huggies
  wipes, a tube of Desitin diaper cream, a baby bottle of warm formula, a blue
  pacifier, a yellow rattle, a brown teddy bear, a bottle of Johnson's baby
  powder, a digital thermometer, a clean white onesie, a dirty bib and a board
  book of Goodnight Moon.
requests:
  - text: "she feels a bit warm to me, I want to see if she's running a fever"
    kind: need
    targets: [thermometer-1]
  - text: "give me one of her toys"
    kind: category
    targets: [rattle-1, teddy-1]
  - text: "can you pass me the Desitin"
    kind: brand
    targets: [cream-1]
  - text: "something for him to wear, not the bib, that's filthy"
    kind: negation
    targets: [onesie-1]
  - text: "that bib's disgusting, give it here and I'll chuck it in the wash"
    kind: reference
    targets: [bib-1]
  - text: "the dummy or the rattle, anything to stop the crying"
    kind: alternative
    targets: [pacifier-1, rattle-1]
    why: A dummy is the pacifier.
  - text: "something to read to her at bedtime"
    kind: use
    targets: [book-1]
  - text: "which thing is warm?"
    kind: property
    targets: [bottle-1]
objects:
  - id: diapers-1
    category: diaper pack
    brand: pampers
    position: [-0.55, 0.50, 0.10]
  - id: wipes-1
    category: wet wipes
    brand: huggies
    position: [-0.40, 0.45, 0.03]
  - id: cream-1
    category: tube
    brand: desitin
    contents: diaper cream
    position: [-0.30, 0.20, 0.015]
  - id: bottle-1
    category: baby bottle
    contents: formula
    state: warm
    position: [0.45, 0.40, 0.08]
  - id: pacifier-1
    category: pacifier
    color: blue
    position: [0.20, 0.15, 0.01]
  - id: rattle-1
    category: rattle
    color: yellow
    position: [0.30, 0.20, 0.02]
  - id: teddy-1
    category: teddy bear
    color: brown
    position: [0.55, 0.60, 0.12]
  - id: powder-1
    category: bottle
    brand: johnson's
    contents: baby powder
    position: [-0.20, 0.55, 0.08]
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.05, 0.20, 0.01]
  - id: onesie-1
    category: onesie
    color: white
    state: clean
    position: [0.00, 0.45, 0.02]
  - id: bib-1
    category: bib
    state: dirty
    position: [0.15, 0.35, 0.005]
  - id: book-1
    category: book
    kind: board book
    title: Goodnight Moon
    position: [0.35, 0.55, 0.01]
