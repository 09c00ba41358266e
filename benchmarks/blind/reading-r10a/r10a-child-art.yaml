name: r10a-child-art
batch: "reading-r10a"
style: "child"
description: >
  I did painting today! There's three paint pots red and yellow and blue and the blue one
  falled over and spilled everywhere. My rainbow picture is in the middle dont touch it its
  still wet. I got glitter glue too. There's two brushes a fat one and a skinny one. The
  water cup is all dirty now it was clean before.
requests:
  - text: the yellow paint
    targets: [pot-2]
  - text: a paintbrush
    targets: [brush-1, brush-2]
  - text: the skinny brush
    targets: [brush-2]
  - text: my rainbow picture
    targets: [painting-1]
  - text: the glitter glue
    targets: [glue-1]
  - text: the paint that spilled
    targets: [pot-3]
objects:
  - id: pot-1
    category: paint pot
    position: [-0.35, 0.55, 0.03]
    color: red
  - id: pot-2
    category: paint pot
    position: [-0.25, 0.55, 0.03]
    color: yellow
  - id: pot-3
    category: paint pot
    position: [-0.15, 0.58, 0.02]
    color: blue
    state: spilled
  - id: painting-1
    category: painting
    position: [0.0, 0.3, 0.001]
    subject: rainbow
    state: wet
  - id: glue-1
    category: glue
    position: [0.3, 0.5, 0.04]
    kind: glitter
  - id: brush-1
    category: paintbrush
    position: [0.25, 0.2, 0.01]
    size: 2
  - id: brush-2
    category: paintbrush
    position: [0.32, 0.2, 0.005]
    size: 1
  - id: cup-1
    category: cup
    position: [0.42, 0.35, 0.05]
    contents: water
    state: dirty
