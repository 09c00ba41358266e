name: r8a-stacks-piles-kids-blocks
batch: "reading-r8a"
style: "stacks-piles"
description: >
  On the play table in the kids' room there's a tower of wooden blocks six high: red, yellow, red,
  blue, green, and then a little yellow one right at the very top. Beside it is a pile of three
  picture books with a teddy bear sitting on them. Two toy cars are parked at the front, one on top
  of the other, because my daughter says they are sleeping.
requests:
  - text: a red block
    targets: [block-1, block-3]
  - text: the block on top
    targets: [block-6]
  - text: one of the yellow blocks
    targets: [block-2, block-6]
  - text: the bottom book
    targets: [book-1]
  - text: the teddy
    targets: [teddy-1]
  - text: the car underneath
    targets: [car-1]
  - text: the purple block
    targets: []
objects:
  - {id: block-1, category: block, position: [-0.20, 0.45, 0.025], material: wooden, color: red, size: 2}
  - {id: block-2, category: block, position: [-0.20, 0.45, 0.075], rests_on: block-1, material: wooden, color: yellow, size: 2}
  - {id: block-3, category: block, position: [-0.20, 0.45, 0.125], rests_on: block-2, material: wooden, color: red, size: 2}
  - {id: block-4, category: block, position: [-0.20, 0.45, 0.175], rests_on: block-3, material: wooden, color: blue, size: 2}
  - {id: block-5, category: block, position: [-0.20, 0.45, 0.225], rests_on: block-4, material: wooden, color: green, size: 2}
  - {id: block-6, category: block, position: [-0.20, 0.45, 0.265], rests_on: block-5, material: wooden, color: yellow, size: 1}
  - {id: book-1, category: book, position: [0.15, 0.45, 0.01], kind: picture}
  - {id: book-2, category: book, position: [0.15, 0.45, 0.03], rests_on: book-1, kind: picture}
  - {id: book-3, category: book, position: [0.15, 0.45, 0.05], rests_on: book-2, kind: picture}
  - {id: teddy-1, category: teddy bear, position: [0.15, 0.45, 0.15], rests_on: book-3}
  - {id: car-1, category: toy car, position: [0.00, 0.15, 0.02]}
  - {id: car-2, category: toy car, position: [0.00, 0.15, 0.06], rests_on: car-1}
