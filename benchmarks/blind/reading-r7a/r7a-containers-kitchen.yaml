name: r7a-containers-kitchen
batch: "reading-r7a"
style: "containers"
description: >
  There's a pot on the kitchen table with the lid on and two eggs inside, left over from this morning.
  Next to it are a jar of honey and a jar of strawberry jam, the jam still sealed.
  The fruit bowl has three apples in it (two green, one red) and a banana.
  The teapot is at the back, empty.
requests:
  - text: an egg please
    targets: [egg-1, egg-2]
  - text: the honey
    targets: [jar-1]
  - text: a green apple
    targets: [apple-1, apple-2]
  - text: pass the jam
    targets: [jar-2]
  - text: a jar
    targets: [jar-1, jar-2]
  - text: a piece of fruit
    targets: [apple-1, apple-2, apple-3, banana-1]
objects:
  - id: pot-1
    category: pot
    position: [-0.30, 0.35, 0.07]
  - id: lid-1
    category: lid
    position: [-0.30, 0.35, 0.15]
    rests_on: pot-1
  - id: egg-1
    category: egg
    position: [-0.32, 0.35, 0.03]
    in: pot-1
  - id: egg-2
    category: egg
    position: [-0.28, 0.35, 0.03]
    in: pot-1
  - id: jar-1
    category: jar
    contents: honey
    position: [-0.08, 0.30, 0.06]
  - id: jar-2
    category: jar
    contents: strawberry jam
    state: sealed
    position: [0.02, 0.30, 0.06]
  - id: bowl-1
    category: bowl
    kind: fruit
    position: [0.30, 0.30, 0.05]
  - id: apple-1
    category: apple
    color: green
    position: [0.27, 0.28, 0.06]
    in: bowl-1
  - id: apple-2
    category: apple
    color: green
    position: [0.33, 0.28, 0.06]
    in: bowl-1
  - id: apple-3
    category: apple
    color: red
    position: [0.30, 0.33, 0.06]
    in: bowl-1
  - id: banana-1
    category: banana
    position: [0.30, 0.26, 0.09]
    in: bowl-1
  - id: teapot-1
    category: teapot
    state: empty
    position: [0.00, 0.65, 0.09]
