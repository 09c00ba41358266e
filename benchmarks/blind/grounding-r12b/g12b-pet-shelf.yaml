name: g12b-pet-shelf
batch: "grounding-r12b"
description: >
  A low table by the back door with the pet supplies: a bag of Purina dog food,
  a can of Fancy Feast cat food, a box of Milk-Bone dog biscuits, a leash, a
  rubber squeaky ball, a feather wand cat toy, a lint roller, a roll of poop
  bags, a bottle of flea shampoo, a pair of nail clippers, a pet brush and an
  empty water bowl.
requests:
  - text: time to take Rex out for his walk
    kind: need
    targets: [leash-1, roll-1]
    why: the leash, and poop bags are what you take on a walk
  - text: I want one of the toys
    kind: category
    targets: [ball-1, wand-1]
  - text: something the cat would play with, not that squeaky thing
    kind: combined
    targets: [wand-1]
  - text: some food that isn't meant for the dog
    kind: negation
    targets: [can-1]
  - text: grab the Milk-Bones, he's been good
    kind: brand
    targets: [box-1]
  - text: I've got dog hair all over my black pants, help
    kind: use
    targets: [roller-1]
  - text: that bowl's bone dry, pass it so I can fill it up
    kind: reference
    targets: [bowl-1]
objects:
  - {id: bag-1, category: bag, brand: purina, contents: dog food, position: [-0.55, 0.45, 0.15]}
  - {id: can-1, category: can, brand: fancy feast, contents: cat food, position: [-0.38, 0.40, 0.03]}
  - {id: box-1, category: box, brand: milk-bone, contents: dog biscuits, position: [-0.25, 0.45, 0.10]}
  - {id: leash-1, category: leash, position: [-0.45, 0.15, 0.01]}
  - {id: ball-1, category: ball, material: rubber, type: squeaky, position: [-0.20, 0.15, 0.03]}
  - {id: wand-1, category: cat toy, type: feather wand, position: [-0.05, 0.20, 0.01]}
  - {id: roller-1, category: lint roller, position: [0.08, 0.18, 0.03]}
  - {id: roll-1, category: poop bags, position: [0.18, 0.14, 0.02]}
  - {id: bottle-1, category: bottle, contents: flea shampoo, position: [0.10, 0.45, 0.09]}
  - {id: clipper-1, category: nail clippers, position: [0.30, 0.18, 0.01]}
  - {id: brush-1, category: pet brush, position: [0.40, 0.20, 0.02]}
  - {id: bowl-1, category: water bowl, state: empty, position: [0.50, 0.40, 0.03]}
