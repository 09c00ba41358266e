name: r7b-child-kids-room
batch: "reading-r7b"
style: "child"
description: >
  On my table there is my red car and my blue car and the blue one is the
  fastest. Theres my dinosaur his name is Rex and he is green. And my cup with
  juice in it, its apple juice. And a box with all my crayons and my drawing of
  mummy. Oh and Teddy is sitting next to the cup because hes thirsty.
requests:
  - text: can you get me the blue car
    targets: [car-2]
  - text: I want a car
    targets: [car-1, car-2]
  - text: my juice
    targets: [cup-1]
  - text: where's Rex
    targets: [dinosaur-1]
  - text: the yellow car
    targets: []
objects:
  - id: car-1
    category: toy car
    position: [-0.30, 0.20, 0.02]
    color: red
  - id: car-2
    category: toy car
    position: [-0.18, 0.22, 0.02]
    color: blue
  - id: dinosaur-1
    category: toy dinosaur
    position: [0.0, 0.35, 0.05]
    color: green
  - id: cup-1
    category: cup
    position: [0.25, 0.40, 0.05]
    contents: apple juice
  - id: teddy-1
    category: teddy bear
    position: [0.36, 0.42, 0.10]
  - id: box-1
    category: box
    position: [-0.30, 0.55, 0.03]
    contents: crayons
  - id: drawing-1
    category: drawing
    position: [0.05, 0.60, 0.001]
