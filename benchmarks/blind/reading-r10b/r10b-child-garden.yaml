name: r10b-child-garden
batch: "reading-r10b"
style: "child"
description: >
  its the picnic table in the garden. my bucket is orange and there are
  snails in it, TWO snails!! i called them Slimy and Speedy. my spade is
  blue. and my water pistol, the purple one, its full up. my sandwich has a
  bite in it. grandads hat is there its the floppy one
requests:
  - text: give me a snail
    targets: [snail-1, snail-2]
  - text: the blue spade
    targets: [spade-1]
  - text: grandad's hat
    targets: [hat-1]
  - text: where's the water gun
    targets: [pistol-1]
  - text: the red bucket
    targets: []
  - text: my sandwich
    targets: [sandwich-1]
objects:
  - id: bucket-1
    category: bucket
    position: [-0.3, 0.4, 0.08]
    color: orange
  - id: snail-1
    category: snail
    position: [-0.32, 0.4, 0.02]
    in: bucket-1
  - id: snail-2
    category: snail
    position: [-0.28, 0.41, 0.02]
    in: bucket-1
  - id: spade-1
    category: spade
    position: [-0.1, 0.2, 0.01]
    color: blue
  - id: pistol-1
    category: water pistol
    position: [0.15, 0.25, 0.03]
    color: purple
    state: full
  - id: sandwich-1
    category: sandwich
    position: [0.35, 0.15, 0.02]
    state: bitten
  - id: hat-1
    category: hat
    position: [0.2, 0.65, 0.05]
    owner: grandad
    kind: floppy
