name: r6b-child-kitchen-breakfast
batch: "reading-r6b"
style: "child"
description: >
  Its breakfast. Daddy has his big coffee cup and I have my little cup with a
  cat on it and it has milk in. My bowl has coco pops in and my spoon is in it
  too. The cereal box is next to my bowl. There is a banana and it has brown
  spots and I dont like the spotty ones. And theres toast on a plate, two toast,
  one has jam and the other one just has butter. Daddys spoon is on the table
  next to his cup.
requests:
  - text: the big cup
    targets: [cup-1]
  - text: a spoon
    targets: [spoon-1, spoon-2]
  - text: the toast with jam on it
    targets: [toast-1]
  - text: a piece of toast
    targets: [toast-1, toast-2]
  - text: the cup with the cat
    targets: [cup-2]
  - text: the cereal
    targets: [box-1]
objects:
  - id: cup-1
    category: cup
    position: [0.32, 0.40, 0.06]
    size: 2
    kind: coffee
    owner: daddy
  - id: spoon-2
    category: spoon
    position: [0.42, 0.34, 0.005]
    owner: daddy
  - id: cup-2
    category: cup
    position: [-0.22, 0.20, 0.04]
    size: 1
    pattern: cat
    contents: milk
  - id: bowl-1
    category: bowl
    position: [-0.08, 0.22, 0.03]
    contents: coco pops
  - id: spoon-1
    category: spoon
    position: [-0.08, 0.22, 0.04]
    in: bowl-1
  - id: box-1
    category: cereal box
    position: [-0.08, 0.40, 0.15]
  - id: banana-1
    category: banana
    position: [0.10, 0.10, 0.02]
    pattern: brown spots
  - id: plate-1
    category: plate
    position: [0.10, 0.42, 0.01]
  - id: toast-1
    category: toast
    position: [0.07, 0.42, 0.02]
    rests_on: plate-1
    topping: jam
  - id: toast-2
    category: toast
    position: [0.13, 0.42, 0.02]
    rests_on: plate-1
    topping: butter
