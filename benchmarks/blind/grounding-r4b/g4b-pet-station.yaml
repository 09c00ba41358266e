name: g4b-pet-station
batch: "grounding-r4b"
description: >
  A counter by the back door where the pets are looked after. There is a metal
  bowl of water, an empty red bowl, a bag of Purina dog food, a can of Friskies
  cat food, a blue leash, a tennis ball, a squeaky rubber duck, a pet brush, a
  roll of poop bags, a jar of Milk-Bone dog treats, a nail clipper, and a bottle
  of flea shampoo.
requests:
  - text: "Rex is panting like mad, he's been out in the heat."
    kind: need
    targets: [bowl-1]
  - text: "Hand me the Friskies."
    kind: brand
    targets: [can-1]
  - text: "Got any toys there?"
    kind: category
    targets: [ball-1, toy-1]
  - text: "Something to trim his claws."
    kind: use
    targets: [clipper-1]
  - text: "Food that's not for the cat."
    kind: negation
    targets: [bag-1, jar-1]
    why: "The Purina dog food and the Milk-Bone treats are for the dog."
  - text: "Which one squeaks?"
    kind: property
    targets: [toy-1]
  - text: "A toy he can fetch that won't squeak all afternoon."
    kind: combined
    targets: [ball-1]
  - text: "The leash or the ball, we're off to the park."
    kind: alternative
    targets: [leash-1, ball-1]
objects:
  - id: bowl-1
    category: bowl
    contents: water
    material: metal
    position: [-0.40, 0.20, 0.03]
  - id: bowl-2
    category: bowl
    color: red
    state: empty
    position: [-0.25, 0.22, 0.03]
  - id: bag-1
    category: bag
    contents: dog food
    brand: purina
    position: [-0.45, 0.55, 0.15]
  - id: can-1
    category: can
    contents: cat food
    brand: friskies
    position: [-0.10, 0.40, 0.03]
  - id: leash-1
    category: leash
    color: blue
    position: [0.40, 0.15, 0.01]
  - id: ball-1
    category: tennis ball
    position: [0.25, 0.20, 0.03]
  - id: toy-1
    category: squeaky toy
    shape: duck
    material: rubber
    position: [0.15, 0.25, 0.03]
  - id: brush-1
    category: pet brush
    position: [0.05, 0.10, 0.02]
  - id: bags-1
    category: poop bag roll
    position: [0.45, 0.40, 0.02]
  - id: jar-1
    category: jar
    contents: dog treats
    brand: milk-bone
    position: [0.00, 0.55, 0.08]
  - id: clipper-1
    category: nail clipper
    position: [0.30, 0.05, 0.01]
  - id: bottle-1
    category: bottle
    contents: flea shampoo
    position: [0.20, 0.55, 0.09]
