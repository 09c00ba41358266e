name: r9b-stacks-piles-shop
batch: "reading-r9b"
style: "stacks-piles"
description: >
  Two piles of folded t-shirts on the counter. Left pile, bottom to top: black, black, grey.
  Right pile is just two, a white shirt with a striped one on it. A price gun is lying on the
  grey shirt.
requests:
  - text: the grey t-shirt
    targets: [shirt-3]
  - text: a black shirt
    targets: [shirt-1, shirt-2]
  - text: the bottom shirt on the left
    targets: [shirt-1]
  - text: the striped shirt
    targets: [shirt-5]
  - text: the price gun
    targets: [gun-1]
objects:
  - {id: shirt-1, category: t-shirt, color: black, state: folded, position: [-0.2, 0.3, 0.01]}
  - {id: shirt-2, category: t-shirt, color: black, state: folded, rests_on: shirt-1, position: [-0.2, 0.3, 0.03]}
  - {id: shirt-3, category: t-shirt, color: grey, state: folded, rests_on: shirt-2, position: [-0.2, 0.3, 0.05]}
  - {id: gun-1, category: price gun, rests_on: shirt-3, position: [-0.2, 0.3, 0.08]}
  - {id: shirt-4, category: t-shirt, color: white, state: folded, position: [0.2, 0.3, 0.01]}
  - {id: shirt-5, category: t-shirt, pattern: striped, state: folded, rests_on: shirt-4, position: [0.2, 0.3, 0.03]}
