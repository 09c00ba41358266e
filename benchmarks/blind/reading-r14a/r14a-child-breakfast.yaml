name: r14a-child-breakfast
batch: "reading-r14a"
style: "child"
description: >
  This is our breakfast table. I have cereal in my bowl, the one with the
  stars on. Daddy has a bowl too but his is just white and boring. There is
  the milk carton. There are two spoons and one is a baby spoon for my
  brother because he is a baby. There is toast on a plate and a banana that
  is going all brown and yucky. And the jam is the strawberry one in the jar,
  I love it.
requests:
  - text: the bowl with stars
    targets: [bowl-1]
  - text: a spoon
    targets: [spoon-1, spoon-2]
  - text: the baby spoon
    targets: [spoon-2]
  - text: the plate
    targets: [plate-1]
  - text: pass the jam
    targets: [jar-1]
  - text: can I have an orange
    targets: []
  - text: the milk
    targets: [carton-1]
objects:
  - id: bowl-1
    category: bowl
    position: [-0.20, 0.15, 0.04]
    pattern: stars
    contents: cereal
  - id: bowl-2
    category: bowl
    position: [0.25, 0.15, 0.04]
    color: white
  - id: carton-1
    category: carton
    position: [0.0, 0.45, 0.10]
    contents: milk
  - id: spoon-1
    category: spoon
    position: [-0.05, 0.12, 0.005]
  - id: spoon-2
    category: spoon
    position: [0.05, 0.10, 0.005]
    kind: baby
  - id: plate-1
    category: plate
    position: [0.20, 0.45, 0.01]
  - id: toast-1
    category: toast
    position: [0.20, 0.45, 0.025]
    rests_on: plate-1
  - id: banana-1
    category: banana
    position: [-0.35, 0.45, 0.02]
    state: going brown
  - id: jar-1
    category: jar
    position: [-0.10, 0.50, 0.05]
    contents: strawberry jam
