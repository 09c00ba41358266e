name: g11a-nursery-changing-table
batch: "grounding-r11a"
description: >
  A changing table in the nursery: a stack of Pampers diapers, a pack of
  Huggies baby wipes, a tube of Desitin diaper cream, a bottle of Johnson's
  baby shampoo, a baby bottle that was just filled with warm milk, an empty
  baby bottle, a pacifier, a soft rattle, a stuffed bunny, a folded blue
  onesie, and a digital thermometer.
requests:
  - text: "She's fussing and I think she's hungry."
    kind: need
    targets: [bottle-1]
  - text: "Hand me the Pampers, quick."
    kind: brand
    targets: [diapers-1]
  - text: "Give me one of his toys to keep him busy."
    kind: category
    targets: [rattle-1, bunny-1]
  - text: "A bottle, not the one with milk in it."
    kind: negation
    targets: [bottle-2]
    why: In a nursery a bottle means a baby bottle; the shampoo bottle is not what is meant.
  - text: "What can I clean her bottom with?"
    kind: use
    targets: [wipes-1]
  - text: "The one I just filled, pass it back to me."
    kind: reference
    targets: [bottle-1]
  - text: "Something soft she can snuggle with in the crib, but not clothes."
    kind: combined
    targets: [bunny-1, rattle-1]
    why: The stuffed bunny is the obvious one; the rattle is described as soft too, so a parent would accept it.
  - text: "She's teething, I need something cold for her to chew on."
    kind: need
    targets: []
    why: Nothing on the table is cold; the milk is warm and the pacifier is not chilled.
objects:
  - id: diapers-1
    category: diaper
    brand: "pampers"
    quantity: "stack"
    position: [-0.40, 0.50, 0.08]
  - id: wipes-1
    category: baby wipes
    brand: "huggies"
    position: [-0.25, 0.45, 0.03]
  - id: cream-1
    category: diaper cream
    brand: "desitin"
    position: [-0.15, 0.30, 0.02]
  - id: bottle-3
    category: bottle
    brand: "johnson's"
    contents: "baby shampoo"
    position: [-0.05, 0.55, 0.08]
  - id: bottle-1
    category: baby bottle
    contents: "milk"
    state: "warm"
    position: [0.10, 0.30, 0.08]
  - id: bottle-2
    category: baby bottle
    state: "empty"
    position: [0.18, 0.35, 0.08]
  - id: pacifier-1
    category: pacifier
    position: [0.25, 0.20, 0.01]
  - id: rattle-1
    category: rattle
    material: "soft"
    position: [0.35, 0.25, 0.02]
  - id: bunny-1
    category: stuffed bunny
    position: [0.45, 0.40, 0.08]
  - id: onesie-1
    category: onesie
    color: "blue"
    state: "folded"
    position: [-0.40, 0.20, 0.02]
  - id: thermometer-1
    category: thermometer
    kind: "digital"
    position: [0.50, 0.15, 0.01]
