name: r8a-child-garden
batch: "reading-r8a"
style: "child"
description: >
  We are in the garden!! On the table there is grandpas watering can it is green and really big.
  And my watering can is little and yellow. There is flowers in a pot. And a bucket with three
  snails in it, I found them under the step. Grandpas hat is there and his cup of tea, dont touch it
  its hot.
requests:
  - text: give me one of the snails
    targets: [snail-1, snail-2, snail-3]
  - text: the small watering can
    targets: [watering-can-2]
  - text: grandpa wants his tea
    targets: [cup-1]
  - text: a watering can
    targets: [watering-can-1, watering-can-2]
  - text: the bucket
    targets: [bucket-1]
  - text: pass grandpa his hat
    targets: [hat-1]
objects:
  - {id: watering-can-1, category: watering can, position: [-0.35, 0.55, 0.15], color: green, size: 2}
  - {id: watering-can-2, category: watering can, position: [-0.15, 0.30, 0.08], color: yellow, size: 1}
  - {id: pot-1, category: pot, position: [0.10, 0.60, 0.08], contents: flowers}
  - {id: bucket-1, category: bucket, position: [0.25, 0.35, 0.10]}
  - {id: snail-1, category: snail, position: [0.23, 0.34, 0.03], in: bucket-1}
  - {id: snail-2, category: snail, position: [0.27, 0.36, 0.03], in: bucket-1}
  - {id: snail-3, category: snail, position: [0.25, 0.38, 0.03], in: bucket-1}
  - {id: hat-1, category: hat, position: [0.45, 0.55, 0.05]}
  - {id: cup-1, category: cup, position: [0.40, 0.20, 0.05], contents: tea, state: hot}
