name: g13a-pet-station
batch: "grounding-r13a"
description: >
  A pet-feeding station with a bag of Purina dog food, a can of Fancy Feast
  cat food, an empty steel food bowl, a bowl of water, a red leash, a tennis
  ball, a squeaky rubber duck, a box of Milk-Bone treats, a roll of poop
  bags, a pet brush and a bottle of dog shampoo.
requests:
  - text: "Where are the Milk-Bones?"
    kind: brand
    targets: [box-1]
  - text: "Can you get me some of the pet food?"
    kind: category
    targets: [bag-1, can-1, box-1]
    why: "treats are pet food too"
  - text: "I'm taking the dog out for his walk."
    kind: need
    targets: [leash-1, roll-1]
  - text: "Food that's not for the cat."
    kind: negation
    targets: [bag-1, box-1]
  - text: "Something that squeaks — he goes mad for those."
    kind: property
    targets: [duck-1]
  - text: "I need something to throw for him at the park."
    kind: use
    targets: [ball-1, duck-1]
  - text: "The red leash or the blue one."
    kind: alternative
    targets: [leash-1]
  - text: "The bowl that's steel and empty."
    kind: combined
    targets: [bowl-1]
objects:
  - id: bag-1
    category: bag
    brand: purina
    contents: dog food
    position: [-0.5, 0.6, 0.2]
  - id: can-1
    category: can
    brand: fancy feast
    contents: cat food
    position: [-0.3, 0.4, 0.03]
  - id: bowl-1
    category: bowl
    material: steel
    state: empty
    position: [-0.15, 0.2, 0.03]
  - id: bowl-2
    category: bowl
    contents: water
    position: [0.05, 0.2, 0.03]
  - id: leash-1
    category: leash
    color: red
    position: [0.3, 0.6, 0.01]
  - id: ball-1
    category: tennis ball
    position: [0.2, 0.3, 0.03]
  - id: duck-1
    category: rubber duck
    kind: squeaky
    position: [0.3, 0.3, 0.04]
  - id: box-1
    category: box
    brand: milk-bone
    contents: dog treats
    position: [-0.25, 0.6, 0.08]
  - id: roll-1
    category: roll
    contents: poop bags
    position: [0.45, 0.45, 0.02]
  - id: brush-1
    category: pet brush
    position: [0.5, 0.2, 0.02]
  - id: bottle-1
    category: bottle
    contents: dog shampoo
    position: [0.0, 0.65, 0.1]
