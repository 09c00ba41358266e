name: "g3a-pet-corner"
batch: "grounding-r3a"
description: >
  A pet-care shelf by the back door with a bag of Purina dog food, a can of
  Fancy Feast cat food, a red leash, a pet brush, a bag of Milk-Bone dog
  treats, a tennis ball, a water bowl with a little water left in it, a roll of
  poop bags, a bottle of dog shampoo, a nail clipper and a catnip mouse toy.
requests:
  - text: "I'm taking Rex out for his walk"
    kind: "need"
    targets: ["leash-1", "poopbags-1"]
  - text: "anything canned?"
    kind: "property"
    targets: ["catfood-1"]
  - text: "can he have a Milk-Bone? pass them here"
    kind: "brand"
    targets: ["treats-1"]
  - text: "something the dog can play fetch with"
    kind: "use"
    targets: ["ball-1"]
  - text: "the cat's toy or the tennis ball, whatever"
    kind: "alternative"
    targets: ["catnip-1", "ball-1"]
  - text: "that bowl's almost dry, pass it here so I can refill it"
    kind: "reference"
    targets: ["bowl-1"]
objects:
  - id: "dogfood-1"
    category: "bag"
    brand: "purina"
    contents: "dog food"
    position: [-0.45, 0.5, 0.2]
  - id: "catfood-1"
    category: "can"
    brand: "fancy feast"
    contents: "cat food"
    position: [-0.25, 0.3, 0.03]
  - id: "leash-1"
    category: "leash"
    color: "red"
    position: [-0.1, 0.15, 0.01]
  - id: "brush-1"
    category: "pet brush"
    position: [0.05, 0.25, 0.02]
  - id: "treats-1"
    category: "bag"
    brand: "milk-bone"
    contents: "dog treats"
    position: [-0.2, 0.55, 0.1]
  - id: "ball-1"
    category: "tennis ball"
    position: [0.2, 0.15, 0.035]
  - id: "bowl-1"
    category: "water bowl"
    contents: "water"
    position: [0.35, 0.3, 0.03]
  - id: "poopbags-1"
    category: "poop bags"
    position: [0.1, 0.45, 0.02]
  - id: "shampoo-1"
    category: "bottle"
    contents: "dog shampoo"
    position: [0.45, 0.55, 0.1]
  - id: "clipper-1"
    category: "nail clipper"
    position: [0.3, 0.5, 0.01]
  - id: "catnip-1"
    category: "catnip mouse"
    position: [0.5, 0.2, 0.02]
