name: g10b-nursery-changing-table
batch: "grounding-r10b"
description: >
  A changing table in a nursery with a baby bottle of warm milk, a blue
  pacifier, two folded diapers, a pack of Pampers wipes, a tube of Desitin
  diaper cream, a yellow rattle, a brown teddy bear, a white cotton swaddle
  blanket, a digital thermometer, a board book of Goodnight Moon and a baby
  monitor.
requests:
  - text: "She's been fussing for an hour, I think she's hungry."
    kind: need
    targets: [bottle-1]
  - text: "Pass me the Desitin, her bum's all red."
    kind: brand
    targets: [cream-1]
  - text: "Hand me one of her toys."
    kind: category
    targets: [rattle-1, bear-1]
  - text: "He keeps spitting that dummy out — give it here, I'll rinse it."
    kind: reference
    targets: [pacifier-1]
    why: a dummy is the pacifier.
  - text: "Something to check whether she's running a temperature."
    kind: use
    targets: [thermometer-1]
  - text: "A toy, just not the noisy one — he's nearly asleep."
    kind: negation
    targets: [bear-1]
    why: the rattle is the noisy toy.
  - text: "A diaper or the wipes, either, my hands are full."
    kind: alternative
    targets: [diaper-1, diaper-2, wipes-1]
  - text: "Something soft for her to snuggle."
    kind: property
    targets: [bear-1, blanket-1]
objects:
  - id: bottle-1
    category: baby bottle
    contents: milk
    state: warm
    position: [-0.35, 0.20, 0.08]
  - id: pacifier-1
    category: pacifier
    color: blue
    position: [-0.20, 0.10, 0.01]
  - id: diaper-1
    category: diaper
    state: folded
    position: [0.00, 0.35, 0.02]
  - id: diaper-2
    category: diaper
    state: folded
    position: [0.00, 0.35, 0.04]
    rests_on: diaper-1
  - id: wipes-1
    category: wet wipes
    brand: pampers
    position: [0.15, 0.35, 0.03]
  - id: cream-1
    category: tube
    brand: desitin
    contents: diaper cream
    position: [0.25, 0.30, 0.02]
  - id: rattle-1
    category: rattle
    color: yellow
    position: [-0.10, 0.45, 0.02]
  - id: bear-1
    category: teddy bear
    color: brown
    position: [0.40, 0.50, 0.10]
  - id: blanket-1
    category: blanket
    kind: swaddle
    color: white
    material: cotton
    position: [-0.40, 0.50, 0.03]
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.35, 0.10, 0.01]
  - id: book-1
    category: book
    kind: board book
    title: Goodnight Moon
    position: [0.10, 0.10, 0.01]
  - id: monitor-1
    category: baby monitor
    position: [0.50, 0.60, 0.06]
