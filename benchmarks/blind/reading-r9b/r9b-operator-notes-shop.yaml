name: r9b-operator-notes-shop
batch: "reading-r9b"
style: "operator-notes"
description: >
  Shop counter, 1.2 m wide. Card reader at far right, front. Till roll beside it on the left.
  Centre: basket with 4 apples (2 red, 2 green). Left back: jar of mints. Left front: stack of
  2 paper bags, flat. Receipt pad behind the card reader.
requests:
  - text: a green apple
    targets: [apple-3, apple-4]
  - text: hand me an apple
    targets: [apple-1, apple-2, apple-3, apple-4]
  - text: the mints
    targets: [jar-1]
  - text: the bottom paper bag
    targets: [bag-1]
  - text: card reader
    targets: [reader-1]
objects:
  - {id: reader-1, category: card reader, position: [0.55, 0.1, 0.02]}
  - {id: roll-1, category: till roll, position: [0.42, 0.1, 0.04]}
  - {id: basket-1, category: basket, position: [0.0, 0.3, 0.07]}
  - {id: apple-1, category: apple, color: red, in: basket-1, position: [-0.04, 0.3, 0.08]}
  - {id: apple-2, category: apple, color: red, in: basket-1, position: [0.04, 0.3, 0.08]}
  - {id: apple-3, category: apple, color: green, in: basket-1, position: [-0.04, 0.34, 0.08]}
  - {id: apple-4, category: apple, color: green, in: basket-1, position: [0.04, 0.34, 0.08]}
  - {id: jar-1, category: jar, contents: mints, position: [-0.45, 0.5, 0.06]}
  - {id: bag-1, category: paper bag, position: [-0.45, 0.12, 0.002]}
  - {id: bag-2, category: paper bag, rests_on: bag-1, position: [-0.45, 0.12, 0.006]}
  - {id: pad-1, category: receipt pad, position: [0.55, 0.3, 0.01]}
