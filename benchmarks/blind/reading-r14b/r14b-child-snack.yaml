name: r14b-child-snack
batch: "reading-r14b"
style: "child"
description: >-
  Me and my sister are having snack on the kitchen table. I have a apple and she
  has a banana. There is a bowl of grapes to but they are the green kind not the
  purple kind. Mommy put 2 cups of juice and mine is the dinosaur cup. There is
  cookies on a plate, there is three and one has a bite in it (NOT me). And a
  napkin.
requests:
  - text: the dinosaur cup
    targets: [cup-1]
  - text: a cookie nobody bit
    targets: [cookie-1, cookie-3]
  - text: can I have some juice
    targets: [cup-1, cup-2]
  - text: the banana
    targets: [banana-1]
  - text: a cookie
    targets: [cookie-1, cookie-2, cookie-3]
  - text: the grapes
    targets: [bowl-1]
objects:
  - id: apple-1
    category: apple
    position: [-0.20, 0.15, 0.04]
    owner: me
  - id: banana-1
    category: banana
    position: [0.20, 0.15, 0.02]
    owner: sister
  - id: bowl-1
    category: bowl
    position: [0.00, 0.50, 0.04]
    contents: green grapes
  - id: cup-1
    category: cup
    position: [-0.30, 0.25, 0.05]
    pattern: dinosaur
    contents: juice
    owner: me
  - id: cup-2
    category: cup
    position: [0.30, 0.25, 0.05]
    contents: juice
  - id: plate-1
    category: plate
    position: [0.00, 0.30, 0.01]
  - id: cookie-1
    category: cookie
    position: [-0.04, 0.30, 0.02]
    rests_on: plate-1
  - id: cookie-2
    category: cookie
    position: [0.00, 0.32, 0.02]
    rests_on: plate-1
    state: bitten
  - id: cookie-3
    category: cookie
    position: [0.04, 0.30, 0.02]
    rests_on: plate-1
  - id: napkin-1
    category: napkin
    position: [0.40, 0.40, 0.002]
