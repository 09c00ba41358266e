name: r5a-child-garden
batch: "reading-r5a"
style: "child"
description: >
  We are in the garden at the table. I have a bug jar and there is a ladybird
  in it, I found her on the roses. My watering can is orange. There's two
  flower pots and one has a flower in it, a pink one, and one only has dirt.
  My spade is there and a snail shell with no snail in it. And a bucket with
  stones that I picked up.
requests:
  - text: the pot with the flower in it
    targets: [pot-1]
  - text: a flower pot
    targets: [pot-1, pot-2]
  - text: the bug jar
    targets: [jar-1]
  - text: my watering can
    targets: [watering-can-1]
  - text: the snail shell
    targets: [shell-1]
  - text: give me the bucket
    targets: [bucket-1]
objects:
  - {id: jar-1, category: jar, position: [-0.35, 0.25, 0.05], kind: bug, contents: ladybird}
  - {id: watering-can-1, category: watering can, position: [0.40, 0.55, 0.10], color: orange}
  - {id: pot-1, category: flower pot, position: [-0.10, 0.50, 0.06], contents: flower, flower_color: pink}
  - {id: pot-2, category: flower pot, position: [0.05, 0.50, 0.06], contents: dirt}
  - {id: spade-1, category: spade, position: [0.20, 0.15, 0.01]}
  - {id: shell-1, category: shell, position: [-0.15, 0.15, 0.015], kind: snail, state: empty}
  - {id: bucket-1, category: bucket, position: [0.40, 0.20, 0.08], contents: stones}
