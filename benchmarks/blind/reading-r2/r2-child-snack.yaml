name: "r2-child-snack"
batch: "reading-r2"
style: "child"
description: "this is my snack. i got a apple and a banana and crackers. the crackers is on a plate. there is three crackers. my cup is the purple one and it has milk in. mommys cup is the yellow one and its coffee dont touch it its hot. mommys cup is at the back."
requests:
  - text: "a cracker"
    targets: ["cracker-1", "cracker-2", "cracker-3"]
  - text: "the purple cup"
    targets: ["cup-purple"]
  - text: "something to drink"
    targets: ["cup-purple", "cup-yellow"]
  - text: "an orange"
    targets: []
objects:
  - id: "apple-1"
    category: "apple"
    position: [-0.22, 0.3, 0.04]
  - id: "banana-1"
    category: "banana"
    position: [-0.06, 0.3, 0.02]
  - id: "plate-1"
    category: "plate"
    position: [0.14, 0.3, 0.01]
  - id: "cracker-1"
    category: "cracker"
    position: [0.11, 0.3, 0.02]
    rests_on: "plate-1"
  - id: "cracker-2"
    category: "cracker"
    position: [0.17, 0.3, 0.02]
    rests_on: "plate-1"
  - id: "cracker-3"
    category: "cracker"
    position: [0.14, 0.34, 0.02]
    rests_on: "plate-1"
  - id: "cup-purple"
    category: "cup"
    position: [0.36, 0.3, 0.05]
    color: "purple"
    contents: "milk"
  - id: "cup-yellow"
    category: "cup"
    position: [0.36, 0.55, 0.05]
    color: "yellow"
    contents: "coffee"
    state: "hot"
    owner: "mommy"
