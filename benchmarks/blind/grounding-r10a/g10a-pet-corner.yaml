name: g10a-pet-corner
batch: "grounding-r10a"
description: >
  On the table by the back door: a bag of Purina dog food, an empty metal food
  bowl that the dog just licked clean, a bowl of water, a leash, a box of poop
  bags, a squeaky rubber duck toy, a tennis ball, a dog brush, a bottle of
  flea shampoo, and a jar of Milk-Bone treats.
requests:
  - text: Rex won't stop scratching. I think he's got fleas.
    kind: need
    targets: [bottle-1]
  - text: Something to take him out for a walk.
    kind: use
    targets: [leash-1]
  - text: The Milk-Bones, he's been a good boy.
    kind: brand
    targets: [jar-1]
  - text: A bowl, not the one with water in it.
    kind: negation
    targets: [bowl-1]
  - text: Something that squeaks.
    kind: property
    targets: [toy-1]
  - text: Kibble or a treat, he's hungry.
    kind: alternative
    targets: [bag-1, jar-1]
  - text: He licked that one clean. Pass it over so I can refill it.
    kind: reference
    targets: [bowl-1]
  - text: Something for him to eat that isn't a treat.
    kind: combined
    targets: [bag-1]
objects:
  - id: bag-1
    category: bag
    brand: purina
    contents: dog food
    position: [-0.45, 0.50, 0.15]
  - id: bowl-1
    category: bowl
    material: metal
    state: empty
    position: [-0.25, 0.20, 0.03]
  - id: bowl-2
    category: bowl
    contents: water
    position: [-0.12, 0.22, 0.03]
  - id: leash-1
    category: leash
    position: [0.00, 0.40, 0.01]
  - id: box-1
    category: box
    contents: poop bags
    position: [0.10, 0.50, 0.03]
  - id: toy-1
    category: dog toy
    kind: rubber duck
    sound: squeaky
    position: [0.15, 0.20, 0.03]
  - id: ball-1
    category: tennis ball
    position: [0.25, 0.25, 0.03]
  - id: brush-1
    category: brush
    position: [0.32, 0.40, 0.02]
  - id: bottle-1
    category: bottle
    contents: flea shampoo
    position: [0.42, 0.45, 0.09]
  - id: jar-1
    category: jar
    brand: milk-bone
    contents: dog treats
    position: [0.52, 0.30, 0.08]
