name: r12b-child-kids-room
batch: "reading-r12b"
style: "child"
description: >
  on my table there is my dinosaur the green one he is a t rex and he is the
  best. and a red car and my other car is blue and its faster. theres crayons
  in a cup and my drawing of a cat but the cat looks like a potato my brother
  said. theres a juice box its apple. and my teddy is sitting at the end his
  name is Mr Buttons because his eyes are buttons!!
requests:
  - text: can I have a car
    targets: [car-1, car-2]
  - text: the red car
    targets: [car-1]
  - text: give me Mr Buttons
    targets: [teddy-1]
  - text: the crayons please
    targets: [cup-1]
  - text: my juice
    targets: [juice-1]
objects:
  - id: dino-1
    category: dinosaur
    position: [-0.3, 0.3, 0.06]
    color: green
    kind: t rex
  - id: car-1
    category: toy car
    position: [-0.05, 0.2, 0.02]
    color: red
  - id: car-2
    category: toy car
    position: [0.08, 0.22, 0.02]
    color: blue
  - id: cup-1
    category: cup
    position: [0.25, 0.45, 0.05]
    contents: crayons
  - id: drawing-1
    category: drawing
    position: [0.0, 0.4, 0.001]
    subject: cat
  - id: juice-1
    category: juice box
    position: [0.3, 0.2, 0.05]
    flavor: apple
  - id: teddy-1
    category: teddy bear
    position: [0.55, 0.35, 0.12]
    name: mr buttons
