name: r7a-child-breakfast
batch: "reading-r7a"
style: "child"
description: >
  Its breakfast. I have toast with jam on my plate. Mummy has a big cup of tea and Daddy has a smaller cup.
  The cereal box has a tiger on it and he is smiling. There is a banana but its all brown and yucky.
  I have a spoon and a fork but I dont need the fork.
requests:
  - text: pass Daddy his cup
    targets: [cup-2]
  - text: the big cup
    targets: [cup-1]
  - text: can you give me a cup
    targets: [cup-1, cup-2]
  - text: the banana
    targets: [banana-1]
  - text: I want the cereal
    targets: [box-1]
  - text: my toast
    targets: [toast-1]
objects:
  - id: plate-1
    category: plate
    position: [0.00, 0.15, 0.01]
  - id: toast-1
    category: toast
    topping: jam
    position: [0.00, 0.15, 0.025]
    rests_on: plate-1
  - id: cup-1
    category: cup
    size: 2
    contents: tea
    owner: mummy
    position: [-0.35, 0.40, 0.06]
  - id: cup-2
    category: cup
    size: 1
    owner: daddy
    position: [0.35, 0.40, 0.04]
  - id: box-1
    category: box
    contents: cereal
    picture: tiger
    position: [0.00, 0.60, 0.15]
  - id: banana-1
    category: banana
    color: brown
    position: [-0.25, 0.20, 0.02]
  - id: spoon-1
    category: spoon
    position: [0.15, 0.12, 0.01]
  - id: fork-1
    category: fork
    position: [-0.15, 0.12, 0.01]
