name: r4a-containers-picnic
batch: "reading-r4a"
style: "containers"
description: >
  Picnic things on the garden table: the blue cool box, lid shut, and inside it
  four cans of lemonade and a bottle of water. A punnet of strawberries. A
  thermos of tea. A paper bag with two cheese sandwiches in it. And a bowl of
  salad with a plate over the top to keep the wasps out.
requests:
  - text: "a lemonade"
    targets: [can-1, can-2, can-3, can-4]
  - text: "the water"
    targets: [bottle-1]
  - text: "a sandwich"
    targets: [sandwich-1, sandwich-2]
  - text: "the strawberries"
    targets: [punnet-1]
  - text: "the salad"
    targets: [bowl-1]
  - text: "something to drink"
    targets: [can-1, can-2, can-3, can-4, bottle-1, thermos-1]
objects:
  - id: coolbox-1
    category: cool box
    position: [-0.3, 0.5, 0.15]
    color: blue
    state: closed
  - id: can-1
    category: can
    position: [-0.36, 0.48, 0.1]
    in: coolbox-1
    contents: lemonade
  - id: can-2
    category: can
    position: [-0.3, 0.48, 0.1]
    in: coolbox-1
    contents: lemonade
  - id: can-3
    category: can
    position: [-0.24, 0.48, 0.1]
    in: coolbox-1
    contents: lemonade
  - id: can-4
    category: can
    position: [-0.36, 0.54, 0.1]
    in: coolbox-1
    contents: lemonade
  - id: bottle-1
    category: bottle
    position: [-0.26, 0.54, 0.12]
    in: coolbox-1
    contents: water
  - id: punnet-1
    category: punnet
    position: [0.1, 0.3, 0.04]
    contents: strawberries
  - id: thermos-1
    category: thermos
    position: [0.3, 0.55, 0.12]
    contents: tea
  - id: bag-1
    category: bag
    position: [0.0, 0.6, 0.05]
    material: paper
  - id: sandwich-1
    category: sandwich
    position: [-0.01, 0.6, 0.03]
    in: bag-1
    kind: cheese
  - id: sandwich-2
    category: sandwich
    position: [0.01, 0.6, 0.05]
    in: bag-1
    kind: cheese
  - id: bowl-1
    category: bowl
    position: [0.42, 0.3, 0.06]
    contents: salad
  - id: plate-1
    category: plate
    position: [0.42, 0.3, 0.125]
    rests_on: bowl-1
