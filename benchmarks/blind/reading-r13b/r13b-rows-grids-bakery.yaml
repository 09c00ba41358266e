name: r13b-rows-grids-bakery
batch: "reading-r13b"
style: "rows-grids"
description: >
  On the bakery counter there are two rows of cupcakes. Front row, left to right:
  chocolate, chocolate, vanilla, strawberry. Back row: three lemon ones and then,
  at the right end, a carrot cake one with a birthday candle stuck in the top. The
  tongs are lying at the left end of the rows.
requests:
  - text: a chocolate cupcake
    targets: [cc-f1, cc-f2]
  - text: the vanilla one
    targets: [cc-f3]
  - text: the one with the candle
    targets: [cc-b4]
  - text: a lemon cupcake
    targets: [cc-b1, cc-b2, cc-b3]
  - text: the second lemon one from the left
    targets: [cc-b2]
  - text: the tongs
    targets: [tongs-1]
  - text: can I have the candle
    targets: [candle-1]
objects:
  - id: cc-f1
    category: cupcake
    position: [-0.15, 0.20, 0.04]
    flavor: chocolate
  - id: cc-f2
    category: cupcake
    position: [-0.05, 0.20, 0.04]
    flavor: chocolate
  - id: cc-f3
    category: cupcake
    position: [0.05, 0.20, 0.04]
    flavor: vanilla
  - id: cc-f4
    category: cupcake
    position: [0.15, 0.20, 0.04]
    flavor: strawberry
  - id: cc-b1
    category: cupcake
    position: [-0.15, 0.30, 0.04]
    flavor: lemon
  - id: cc-b2
    category: cupcake
    position: [-0.05, 0.30, 0.04]
    flavor: lemon
  - id: cc-b3
    category: cupcake
    position: [0.05, 0.30, 0.04]
    flavor: lemon
  - id: cc-b4
    category: cupcake
    position: [0.15, 0.30, 0.04]
    flavor: carrot cake
  - id: candle-1
    category: candle
    position: [0.15, 0.30, 0.10]
    rests_on: cc-b4
    kind: birthday
  - id: tongs-1
    category: tongs
    position: [-0.30, 0.25, 0.01]
