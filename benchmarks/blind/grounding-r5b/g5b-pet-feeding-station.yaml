name: g5b-pet-feeding-station
batch: "grounding-r5b"
description: >
  A pet feeding station with a bag of Purina dog food, a can of Fancy Feast
  cat food, a stainless steel dog bowl full of water, an empty ceramic cat
  bowl, a plastic scoop, a jar of Milk-Bone dog treats, a squeaky rubber
  duck toy, a leash, a lint roller, a bottle of pet shampoo, and a box of
  Frontline flea treatment.
requests:
  - text: "Is there a brush for the dog anywhere in this lot?"
    kind: category
    targets: []
    why: "There is no brush here."
  - text: "Grab me the Fancy Feast."
    kind: brand
    targets: [can-1]
  - text: "Something for the dog to eat that isn't his kibble."
    kind: combined
    targets: [jar-1]
  - text: "The cat's been yowling for her dinner for ten minutes."
    kind: need
    targets: [can-1]
  - text: "Any of the food except the cat's."
    kind: negation
    targets: [bag-1, jar-1]
    why: "The dog food and the dog treats are the other foods."
  - text: "How do I get all this dog hair off my pants?"
    kind: use
    targets: [roller-1]
  - text: "He keeps dropping that squeaky thing at my feet, give it here."
    kind: reference
    targets: [toy-1]
  - text: "The leash or a treat, he's waiting by the door."
    kind: alternative
    targets: [leash-1, jar-1]
objects:
  - id: bag-1
    category: bag
    contents: dog food
    brand: purina
    position: [-0.45, 0.55, 0.20]
  - id: can-1
    category: can
    contents: cat food
    brand: fancy feast
    position: [0.10, 0.30, 0.02]
  - id: bowl-1
    category: bowl
    kind: dog bowl
    material: stainless steel
    contents: water
    position: [-0.15, 0.20, 0.03]
  - id: bowl-2
    category: bowl
    kind: cat bowl
    material: ceramic
    state: empty
    position: [0.20, 0.15, 0.03]
  - id: scoop-1
    category: scoop
    material: plastic
    position: [-0.30, 0.25, 0.02]
  - id: jar-1
    category: jar
    contents: dog treats
    brand: milk-bone
    position: [0.00, 0.55, 0.10]
  - id: toy-1
    category: toy
    kind: squeaky
    shape: duck
    material: rubber
    position: [0.40, 0.20, 0.03]
  - id: leash-1
    category: leash
    position: [0.45, 0.50, 0.01]
  - id: roller-1
    category: lint roller
    position: [0.30, 0.60, 0.03]
  - id: bottle-1
    category: bottle
    contents: pet shampoo
    position: [-0.15, 0.60, 0.10]
  - id: box-2
    category: box
    contents: flea treatment
    brand: frontline
    position: [0.15, 0.60, 0.03]
