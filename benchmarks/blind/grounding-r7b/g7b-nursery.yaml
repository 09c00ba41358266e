name: g7b-nursery
batch: "grounding-r7b"
description: >
  A changing table in a nursery. There is a baby bottle of warm milk, a green
  pacifier, a pack of Pampers baby wipes, a Huggies diaper and a tube of Desitin
  diaper cream. Toys lie at the back: a yellow rattle and a brown teddy bear. A
  blue fleece blanket is folded at the side, next to a thermometer, a board book
  of Goodnight Moon and a baby monitor.
requests:
  - text: "Hand me one of her toys."
    kind: category
    targets: [rattle-1, bear-1]
    why: "The rattle and the teddy bear are the toys; a pacifier is not a toy."
  - text: "Pass the Desitin, she's got a rash."
    kind: brand
    targets: [tube-1]
  - text: "She feels a bit warm to me."
    kind: need
    targets: [thermometer-1]
  - text: "Something soft I can tuck in next to her."
    kind: property
    targets: [bear-1, blanket-1]
  - text: "Her bottle, is it still warm? Bring it here."
    kind: reference
    targets: [bottle-1]
  - text: "Something to read her before she goes down."
    kind: use
    targets: [book-1]
  - text: "A toy that won't make a racket."
    kind: negation
    targets: [bear-1]
    why: "The rattle makes noise; the teddy bear does not."
  - text: "The blue fleecy one, not the bear."
    kind: combined
    targets: [blanket-1]
objects:
  - id: bottle-1
    category: baby bottle
    contents: milk
    state: warm
    position: [-0.40, 0.15, 0.08]
  - id: pacifier-1
    category: pacifier
    color: green
    position: [-0.30, 0.12, 0.01]
  - id: pack-1
    category: pack
    brand: pampers
    contents: baby wipes
    position: [-0.15, 0.20, 0.03]
  - id: diaper-1
    category: diaper
    brand: huggies
    position: [0.00, 0.15, 0.01]
  - id: tube-1
    category: tube
    brand: desitin
    contents: diaper cream
    position: [0.12, 0.15, 0.02]
  - id: rattle-1
    category: rattle
    color: yellow
    position: [-0.20, 0.50, 0.02]
  - id: bear-1
    category: teddy bear
    color: brown
    position: [0.05, 0.52, 0.10]
  - id: blanket-1
    category: blanket
    color: blue
    material: fleece
    state: folded
    position: [0.45, 0.30, 0.04]
  - id: thermometer-1
    category: thermometer
    position: [0.30, 0.15, 0.01]
  - id: book-1
    category: board book
    title: goodnight moon
    position: [0.30, 0.40, 0.01]
  - id: monitor-1
    category: baby monitor
    position: [0.40, 0.55, 0.06]
