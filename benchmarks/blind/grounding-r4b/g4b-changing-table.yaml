name: g4b-changing-table
batch: "grounding-r4b"
description: >
  A baby changing table. There are two Pampers diapers, one stacked on the
  other, a pack of Huggies baby wipes, a tube of Desitin diaper cream, a bottle
  of Johnson's baby powder, a green pacifier, a baby bottle of warm milk, a
  clean yellow onesie, a dirty white onesie, a thermometer, a rattle, a bottle
  of Infant Tylenol, and a roll of diaper disposal bags.
requests:
  - text: "Pampers, quick, he's wriggling!"
    kind: brand
    targets: [diaper-1, diaper-2]
  - text: "She's fussing and rooting around, I think she's hungry."
    kind: need
    targets: [bottle-2]
  - text: "That dirty onesie, hand it to me so it can go in the hamper."
    kind: reference
    targets: [onesie-2]
  - text: "Something I can take her temperature with."
    kind: use
    targets: [thermometer-1]
  - text: "Any bottle that isn't the baby's milk?"
    kind: negation
    targets: [bottle-1, bottle-3]
    why: "The baby powder and the Infant Tylenol both come in bottles."
  - text: "Powder or the cream, whichever you reach first."
    kind: alternative
    targets: [bottle-1, tube-1]
  - text: "Something to settle him down that isn't the bottle."
    kind: combined
    targets: [pacifier-1, rattle-1]
    why: "A pacifier soothes; a rattle distracts."
  - text: "Is there any medicine up there?"
    kind: category
    targets: [bottle-3, tube-1]
    why: "Infant Tylenol is a medicine; Desitin is a medicated ointment."
objects:
  - id: diaper-1
    category: diaper
    brand: pampers
    position: [-0.30, 0.30, 0.01]
  - id: diaper-2
    category: diaper
    brand: pampers
    position: [-0.30, 0.30, 0.03]
    rests_on: diaper-1
  - id: wipes-1
    category: baby wipes
    brand: huggies
    position: [-0.10, 0.40, 0.03]
  - id: tube-1
    category: tube
    contents: diaper cream
    brand: desitin
    position: [0.05, 0.45, 0.02]
  - id: bottle-1
    category: bottle
    contents: baby powder
    brand: "johnson's"
    position: [0.15, 0.50, 0.08]
  - id: pacifier-1
    category: pacifier
    color: green
    position: [0.30, 0.20, 0.01]
  - id: bottle-2
    category: baby bottle
    contents: milk
    state: warm
    position: [0.40, 0.35, 0.08]
  - id: onesie-1
    category: onesie
    color: yellow
    state: clean
    position: [-0.45, 0.55, 0.01]
  - id: onesie-2
    category: onesie
    color: white
    state: dirty
    position: [0.50, 0.10, 0.01]
  - id: thermometer-1
    category: thermometer
    position: [0.25, 0.55, 0.01]
  - id: rattle-1
    category: rattle
    position: [0.35, 0.12, 0.02]
  - id: bottle-3
    category: bottle
    contents: infant pain reliever
    brand: tylenol
    position: [0.00, 0.60, 0.05]
  - id: bags-1
    category: bag roll
    position: [-0.50, 0.20, 0.03]
