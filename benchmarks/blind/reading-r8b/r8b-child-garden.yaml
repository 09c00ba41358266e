name: r8b-child-garden
batch: "reading-r8b"
style: "child"
description: >
  We are having a tea party on the table in the garden!!! Teddy is sitting on
  the table next to the teapot. The teapot is pink and it has flowers on. There
  are three little cups and two of them have got saucers but the yellow one
  hasnt. I put a worm in the yellow cup but mum said no so now its only got mud
  in it. There is a plate with four biscuits on and one of them is broken
  because I sat on it. My watering can is on there too, its green.
requests:
  - text: the yellow cup
    targets: [cup-1]
  - text: can I have a biscuit
    targets: [biscuit-1, biscuit-2, biscuit-3, biscuit-4]
  - text: the broken biscuit
    targets: [biscuit-4]
  - text: fetch teddy
    targets: [teddy-1]
  - text: a saucer
    targets: [saucer-1, saucer-2]
  - text: a cup
    targets: [cup-1, cup-2, cup-3]
  - text: the watering can
    targets: [watering-can-1]
objects:
  - id: teddy-1
    category: teddy bear
    position: [-0.35, 0.5, 0.1]
  - id: teapot-1
    category: teapot
    color: pink
    pattern: flowers
    position: [-0.15, 0.5, 0.08]
  - id: cup-1
    category: cup
    color: yellow
    size: little
    contents: mud
    position: [0.15, 0.25, 0.03]
  - id: saucer-1
    category: saucer
    position: [-0.1, 0.25, 0.005]
  - id: cup-2
    category: cup
    size: little
    rests_on: saucer-1
    position: [-0.1, 0.25, 0.035]
  - id: saucer-2
    category: saucer
    position: [0.02, 0.22, 0.005]
  - id: cup-3
    category: cup
    size: little
    rests_on: saucer-2
    position: [0.02, 0.22, 0.035]
  - id: plate-1
    category: plate
    position: [0.3, 0.45, 0.01]
  - id: biscuit-1
    category: biscuit
    rests_on: plate-1
    position: [0.28, 0.44, 0.02]
  - id: biscuit-2
    category: biscuit
    rests_on: plate-1
    position: [0.32, 0.44, 0.02]
  - id: biscuit-3
    category: biscuit
    rests_on: plate-1
    position: [0.28, 0.48, 0.02]
  - id: biscuit-4
    category: biscuit
    state: broken
    rests_on: plate-1
    position: [0.32, 0.48, 0.02]
  - id: watering-can-1
    category: watering can
    color: green
    position: [0.45, 0.7, 0.12]
