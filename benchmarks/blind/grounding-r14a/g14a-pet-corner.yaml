name: g14a-pet-corner
batch: "grounding-r14a"
description: >
  A shelf of pet supplies by the back door: a bag of Purina dog food, a can of
  Fancy Feast cat food, a red leash, a toy mouse, a tennis ball, a pet brush and
  a roll of poop bags. There is a bottle of flea shampoo, a bowl of water, a jar
  of dog treats, a pair of nail clippers, a blue collar and a lint roller.
requests:
  - text: "I'm taking the dog out for his walk."
    kind: need
    targets: [leash-1, roll-1]
    why: a walk needs the leash and poop bags
  - text: "Grab the Fancy Feast, she's yowling."
    kind: brand
    targets: [can-1]
  - text: "Find me something the pets can play with."
    kind: category
    targets: [toy-1, ball-1]
  - text: "Something to get the dog hair off my coat"
    kind: use
    targets: [roller-1]
  - text: "Food that isn't for the cat"
    kind: negation
    targets: [bag-1, jar-1]
  - text: "Anything that bounces?"
    kind: property
    targets: [ball-1]
  - text: "That bowl's been sitting out all day, hand it here so I can refill it."
    kind: reference
    targets: [bowl-1]
  - text: "The blue leash"
    kind: combined
    targets: []
    why: the leash is red; the blue thing is the collar
objects:
  - id: bag-1
    category: bag
    brand: purina
    contents: dog food
    position: [-0.45, 0.45, 0.18]
  - id: can-1
    category: can
    brand: fancy feast
    contents: cat food
    position: [-0.30, 0.25, 0.03]
  - id: leash-1
    category: leash
    color: red
    position: [-0.20, 0.15, 0.01]
  - id: toy-1
    category: toy
    kind: mouse
    position: [-0.10, 0.10, 0.02]
  - id: ball-1
    category: tennis ball
    position: [-0.02, 0.12, 0.03]
  - id: brush-1
    category: brush
    kind: pet
    position: [0.08, 0.15, 0.02]
  - id: roll-1
    category: poop bag
    position: [0.15, 0.20, 0.03]
  - id: bottle-1
    category: bottle
    contents: flea shampoo
    position: [0.25, 0.45, 0.09]
  - id: bowl-1
    category: bowl
    contents: water
    position: [0.30, 0.20, 0.03]
  - id: jar-1
    category: jar
    contents: dog treats
    position: [0.40, 0.45, 0.08]
  - id: clippers-1
    category: nail clippers
    position: [0.42, 0.12, 0.01]
  - id: collar-1
    category: collar
    color: blue
    position: [0.35, 0.10, 0.01]
  - id: roller-1
    category: lint roller
    position: [0.48, 0.30, 0.05]
