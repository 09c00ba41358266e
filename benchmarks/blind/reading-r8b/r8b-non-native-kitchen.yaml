name: r8b-non-native-kitchen
batch: "reading-r8b"
style: "non-native"
description: >
  On kitchen table there is many things. A pot with the lid, inside is soup
  from yesterday. Near of the pot are two plate white and one plate blue, the
  blue is little bit chipped. Also bread, half of loaf, it stay on wooden
  board, and knife for bread is next to board. Salt is in small glass jar. I
  forget to say — there is also one apple green in the front.
requests:
  - text: the soup
    targets: [pot-1]
  - text: a white plate
    targets: [plate-1, plate-2]
  - text: give me a plate
    targets: [plate-1, plate-2, plate-3]
  - text: the chipped plate
    targets: [plate-3]
  - text: the bread knife
    targets: [knife-1]
  - text: pass the salt
    targets: [jar-1]
  - text: the apple
    targets: [apple-1]
objects:
  - id: pot-1
    category: pot
    contents: soup
    position: [-0.3, 0.55, 0.08]
  - id: lid-1
    category: lid
    rests_on: pot-1
    position: [-0.3, 0.55, 0.165]
  - id: plate-1
    category: plate
    color: white
    position: [-0.05, 0.5, 0.01]
  - id: plate-2
    category: plate
    color: white
    position: [0.15, 0.5, 0.01]
  - id: plate-3
    category: plate
    color: blue
    state: chipped
    position: [0.05, 0.32, 0.01]
  - id: board-1
    category: board
    material: wooden
    position: [0.38, 0.35, 0.01]
  - id: bread-1
    category: bread
    state: half loaf
    rests_on: board-1
    position: [0.38, 0.35, 0.06]
  - id: knife-1
    category: knife
    kind: bread
    position: [0.5, 0.3, 0.01]
  - id: jar-1
    category: jar
    contents: salt
    material: glass
    size: small
    position: [-0.4, 0.3, 0.04]
  - id: apple-1
    category: apple
    color: green
    position: [0.0, 0.1, 0.04]
