name: g9b-pet-counter
batch: "grounding-r9b"
description: >
  A laundry room counter used for the pets. There is a bag of Purina dog food, a
  can of Fancy Feast cat food, a box of Milk-Bone dog treats, and a steel food
  bowl. A leash, a roll of poop bags, a lint roller, a flea comb and a squeaky
  rubber duck toy lie in a row. A bottle of pet shampoo and a can of Diet Coke
  stand at the back.
requests:
  - text: the dog's been good, can he have a treat
    kind: need
    targets: [box-1]
  - text: I'm taking him for a walk
    kind: need
    targets: [leash-1, roll-1]
  - text: food for the cat, not the dog's
    kind: negation
    targets: [can-1]
  - text: something to get the dog hair off my black pants
    kind: use
    targets: [roller-1]
  - text: that noisy toy he loves, where is it
    kind: reference
    targets: [toy-1]
  - text: the Fancy Feast or the Purina, whichever I feed first
    kind: alternative
    targets: [can-1, bag-2]
  - text: something for me to drink that has no sugar
    kind: combined
    targets: [can-2]
objects:
  - {id: bag-2, category: bag, brand: purina, contents: dog food, position: [-0.40, 0.40, 0.15]}
  - {id: can-1, category: can, brand: fancy feast, contents: cat food, position: [-0.25, 0.20, 0.03]}
  - {id: box-1, category: box, brand: milk-bone, contents: dog treats, position: [-0.15, 0.35, 0.08]}
  - {id: bowl-1, category: bowl, material: steel, position: [-0.05, 0.15, 0.03]}
  - {id: leash-1, category: leash, position: [0.05, 0.10, 0.01]}
  - {id: roll-1, category: poop bags, position: [0.12, 0.10, 0.02]}
  - {id: roller-1, category: lint roller, position: [0.20, 0.10, 0.03]}
  - {id: comb-1, category: flea comb, position: [0.28, 0.10, 0.01]}
  - {id: toy-1, category: dog toy, kind: rubber duck, state: squeaky, position: [0.36, 0.10, 0.03]}
  - {id: bottle-1, category: bottle, contents: pet shampoo, position: [0.30, 0.40, 0.10]}
  - {id: can-2, category: can, brand: diet coke, contents: diet cola, position: [0.45, 0.40, 0.06]}
