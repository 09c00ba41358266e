name: r9b-stacks-piles-kidsroom
batch: "reading-r9b"
style: "stacks-piles"
description: >
  On the play table there's a tower of wooden blocks, five high: red at the bottom, then
  yellow, blue, another red, and a green one on the very top. Beside the tower is a pile of
  three picture books, the dinosaur book on top, the one about the moon underneath it, and a
  big atlas at the bottom. A teddy bear is leaning against the books, and a toy train sits
  on top of the dinosaur book.
requests:
  - text: the block on top
    targets: [block-5]
  - text: a red block
    targets: [block-1, block-4]
  - text: the blue block
    targets: [block-3]
  - text: the atlas
    targets: [book-1]
  - text: the moon book
    targets: [book-2]
  - text: a book
    targets: [book-1, book-2, book-3]
  - text: the train
    targets: [train-1]
objects:
  - {id: block-1, category: block, material: wooden, color: red, position: [-0.2, 0.3, 0.025]}
  - {id: block-2, category: block, material: wooden, color: yellow, rests_on: block-1, position: [-0.2, 0.3, 0.075]}
  - {id: block-3, category: block, material: wooden, color: blue, rests_on: block-2, position: [-0.2, 0.3, 0.125]}
  - {id: block-4, category: block, material: wooden, color: red, rests_on: block-3, position: [-0.2, 0.3, 0.175]}
  - {id: block-5, category: block, material: wooden, color: green, rests_on: block-4, position: [-0.2, 0.3, 0.225]}
  - {id: book-1, category: book, kind: atlas, position: [0.15, 0.3, 0.015]}
  - {id: book-2, category: book, topic: moon, rests_on: book-1, position: [0.15, 0.3, 0.04]}
  - {id: book-3, category: book, topic: dinosaur, rests_on: book-2, position: [0.15, 0.3, 0.06]}
  - {id: train-1, category: toy train, rests_on: book-3, position: [0.15, 0.3, 0.09]}
  - {id: teddy-1, category: teddy bear, position: [0.32, 0.3, 0.1]}
