name: r14a-stacks-piles-laundry
batch: "reading-r14a"
style: "stacks-piles"
description: >
  Folding table in the laundry room, three piles. Left pile: jeans on the
  bottom, two grey t-shirts on those, and a black hoodie on top. Middle pile:
  a big blue bath towel underneath two small white hand towels. On the right
  my socks, balled up in pairs, make a little pyramid: two pairs side by side
  at the bottom and a striped pair sitting on top of both.
requests:
  - text: the jeans
    targets: [jeans-1]
  - text: a grey t-shirt
    targets: [tshirt-1, tshirt-2]
  - text: a hand towel
    targets: [towel-2, towel-3]
  - text: the striped socks
    targets: [socks-3]
  - text: a pair of socks
    targets: [socks-1, socks-2, socks-3]
  - text: the hoodie
    targets: [hoodie-1]
  - text: the big towel
    targets: [towel-1]
objects:
  - id: jeans-1
    category: jeans
    position: [-0.40, 0.35, 0.02]
  - id: tshirt-1
    category: t-shirt
    position: [-0.40, 0.35, 0.05]
    rests_on: jeans-1
    color: grey
  - id: tshirt-2
    category: t-shirt
    position: [-0.40, 0.35, 0.07]
    rests_on: tshirt-1
    color: grey
  - id: hoodie-1
    category: hoodie
    position: [-0.40, 0.35, 0.10]
    rests_on: tshirt-2
    color: black
  - id: towel-1
    category: towel
    position: [0.0, 0.35, 0.025]
    color: blue
    kind: bath
    size: 2
  - id: towel-2
    category: towel
    position: [0.0, 0.35, 0.06]
    rests_on: towel-1
    color: white
    kind: hand
    size: 1
  - id: towel-3
    category: towel
    position: [0.0, 0.35, 0.08]
    rests_on: towel-2
    color: white
    kind: hand
    size: 1
  - id: socks-1
    category: socks
    position: [0.36, 0.35, 0.03]
  - id: socks-2
    category: socks
    position: [0.44, 0.35, 0.03]
  - id: socks-3
    category: socks
    position: [0.40, 0.35, 0.085]
    rests_on: [socks-1, socks-2]
    pattern: striped
