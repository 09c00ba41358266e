name: r6a-child-garden-table
batch: "reading-r6a"
style: "child"
description: >
  me and grandpa put stuff on the garden table. there is a bucket and it has three snails in it.
  they are called sammy and bob and slimy, slimy is the biggest. there is a watering can its
  yellow. and a big flowerpot with no flower yet just mud. and grandpas hat with a ladybird on
  it!! its not a real ladybird its plastic. and my spade
requests:
  - text: "the snail called Bob"
    targets: [snail-2]
  - text: "the biggest snail"
    targets: [snail-3]
  - text: "a snail"
    targets: [snail-1, snail-2, snail-3]
  - text: "grandpa's hat"
    targets: [hat-1]
  - text: "the watering can"
    targets: [can-1]
  - text: "a flower"
    targets: []
  - text: "the ladybird"
    targets: [ladybird-1]
objects:
  - id: bucket-1
    category: bucket
    position: [-0.3, 0.4, 0.1]
  - id: snail-1
    category: snail
    position: [-0.32, 0.4, 0.03]
    in: bucket-1
    name: sammy
    size: 1
  - id: snail-2
    category: snail
    position: [-0.28, 0.42, 0.03]
    in: bucket-1
    name: bob
    size: 1
  - id: snail-3
    category: snail
    position: [-0.3, 0.37, 0.03]
    in: bucket-1
    name: slimy
    size: 2
  - id: can-1
    category: watering can
    position: [0.35, 0.5, 0.12]
    color: yellow
  - id: pot-1
    category: flowerpot
    position: [0.0, 0.6, 0.1]
    size: big
    contents: mud
  - id: hat-1
    category: hat
    position: [0.1, 0.25, 0.05]
    owner: grandpa
  - id: ladybird-1
    category: ladybird
    position: [0.1, 0.25, 0.11]
    rests_on: hat-1
    material: plastic
  - id: spade-1
    category: spade
    position: [-0.1, 0.15, 0.02]
