name: g7a-bathroom-shelf
batch: "grounding-r7a"
description: >
  A bathroom shelf. A glass cup holds a blue toothbrush and a pink toothbrush.
  Next to it are a tube of mint Colgate toothpaste, a Gillette razor, a can of
  Barbasol shaving cream, a bottle of Head & Shoulders shampoo, a green bottle
  of Cool Mint Listerine, a bottle of Nivea lotion, a ChapStick, a box of
  Kleenex, a container of waxed mint floss and a bar of soap.
requests:
  - kind: brand
    text: have you seen the Listerine?
    targets: [bottle-2]
  - kind: need
    text: my lips are so chapped and my hands feel like sandpaper
    targets: [bottle-3, chapstick-1]
  - kind: category
    text: a toothbrush, please
    targets: [toothbrush-1, toothbrush-2]
  - kind: negation
    text: the toothbrush that's not pink
    targets: [toothbrush-1]
  - kind: use
    text: I've got spinach stuck between my teeth, what can I use?
    targets: [floss-1, toothbrush-1, toothbrush-2]
    why: Floss is best, but a toothbrush would also do the job.
  - kind: property
    text: anything minty up there?
    targets: [toothpaste-1, bottle-2, floss-1]
  - kind: reference
    text: that cup the brushes are standing in, grab it
    targets: [cup-1]
  - kind: alternative
    text: I want to shave, get me the razor or the foam
    targets: [razor-1, can-1]
objects:
  - id: cup-1
    category: cup
    material: glass
    position: [-0.30, 0.10, 0.05]
  - id: toothbrush-1
    category: toothbrush
    color: blue
    position: [-0.31, 0.10, 0.10]
    in: cup-1
  - id: toothbrush-2
    category: toothbrush
    color: pink
    position: [-0.29, 0.10, 0.10]
    in: cup-1
  - id: toothpaste-1
    category: toothpaste
    brand: colgate
    flavor: mint
    position: [-0.15, 0.12, 0.02]
  - id: razor-1
    category: razor
    brand: gillette
    position: [0.00, 0.08, 0.01]
  - id: can-1
    category: shaving cream
    brand: barbasol
    position: [0.10, 0.15, 0.08]
  - id: bottle-1
    category: shampoo
    brand: head & shoulders
    position: [0.22, 0.15, 0.10]
  - id: bottle-2
    category: mouthwash
    brand: listerine
    color: green
    flavor: mint
    position: [0.34, 0.15, 0.11]
  - id: bottle-3
    category: lotion
    brand: nivea
    position: [0.45, 0.14, 0.09]
  - id: chapstick-1
    category: lip balm
    brand: chapstick
    position: [0.05, 0.05, 0.01]
  - id: box-1
    category: tissue box
    brand: kleenex
    position: [-0.50, 0.14, 0.06]
  - id: floss-1
    category: dental floss
    kind: waxed
    flavor: mint
    position: [-0.05, 0.05, 0.01]
  - id: soap-1
    category: soap
    kind: bar
    position: [0.55, 0.10, 0.02]
