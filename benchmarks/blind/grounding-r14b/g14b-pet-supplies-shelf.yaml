name: g14b-pet-supplies-shelf
batch: "grounding-r14b"
description: >
  A shelf of pet supplies: a bag of Purina dog food, a can of Fancy Feast cat
  food, a leash, a tennis ball, a squeaky rubber duck, a bottle of flea
  shampoo, a pet brush, a roll of poop bags, an empty metal food bowl, a plastic
  bowl with water in it, and a box of Milk-Bone dog treats.
requests:
  - text: "The dog's whining at the door to go out."
    kind: need
    targets: [leash-1, roll-1]
    why: "A walk needs the leash, and poop bags go along."
  - text: "Open the Fancy Feast for the cat."
    kind: brand
    targets: [can-1]
  - text: "Give me a toy for the dog."
    kind: category
    targets: [ball-1, toy-1]
  - text: "A bowl that isn't empty."
    kind: negation
    targets: [bowl-2]
  - text: "Hand me the one that squeaks."
    kind: property
    targets: [toy-1]
  - text: "His fur's all matted. What can I work the knots out with?"
    kind: use
    targets: [brush-1]
  - text: "Dog food, but not the treats."
    kind: combined
    targets: [bag-1]
  - text: "The Milk-Bones or the ball, whichever he goes for."
    kind: alternative
    targets: [box-1, ball-1]
objects:
  - id: bag-1
    category: bag
    brand: purina
    contents: dog food
    position: [-0.45, 0.40, 0.18]
  - id: can-1
    category: can
    brand: fancy feast
    contents: cat food
    position: [-0.30, 0.25, 0.03]
  - id: leash-1
    category: leash
    position: [-0.20, 0.20, 0.02]
  - id: ball-1
    category: tennis ball
    position: [-0.10, 0.18, 0.03]
  - id: toy-1
    category: rubber duck
    kind: squeaky toy
    position: [0.00, 0.20, 0.04]
  - id: bottle-1
    category: bottle
    contents: flea shampoo
    position: [0.10, 0.40, 0.10]
  - id: brush-1
    category: brush
    kind: pet brush
    position: [0.20, 0.22, 0.02]
  - id: roll-1
    category: poop bag roll
    position: [0.28, 0.20, 0.02]
  - id: bowl-1
    category: bowl
    material: metal
    state: empty
    position: [0.35, 0.35, 0.03]
  - id: bowl-2
    category: bowl
    material: plastic
    contents: water
    position: [0.48, 0.35, 0.03]
  - id: box-1
    category: box
    brand: milk-bone
    contents: dog treats
    position: [0.50, 0.50, 0.10]
