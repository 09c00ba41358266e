name: r4a-rows-grids-bakery
batch: "reading-r4a"
style: "rows-grids"
description: >
  On the bakery counter there's a tray of cupcakes in three rows of four. The
  front row is all vanilla with pink icing, the middle row is chocolate, and
  the back row alternates lemon and carrot, starting with lemon on the left.
  The second cupcake in the middle row has a candle stuck in it. Beside the
  tray, on the right, two slices of cake on a plate and a pair of tongs.
requests:
  - text: "a chocolate cupcake"
    targets: [cupcake-5, cupcake-6, cupcake-7, cupcake-8]
  - text: "the one with the candle"
    targets: [cupcake-6]
  - text: "a lemon cupcake"
    targets: [cupcake-9, cupcake-11]
  - text: "the last one on the right in the back row"
    targets: [cupcake-12]
  - text: "one with pink icing"
    targets: [cupcake-1, cupcake-2, cupcake-3, cupcake-4]
  - text: "the tongs"
    targets: [tongs-1]
  - text: "a slice of cake"
    targets: [slice-1, slice-2]
objects:
  - id: tray-1
    category: tray
    position: [-0.15, 0.4, 0.01]
  - id: cupcake-1
    category: cupcake
    position: [-0.3, 0.3, 0.045]
    rests_on: tray-1
    flavor: vanilla
    icing: pink
  - id: cupcake-2
    category: cupcake
    position: [-0.2, 0.3, 0.045]
    rests_on: tray-1
    flavor: vanilla
    icing: pink
  - id: cupcake-3
    category: cupcake
    position: [-0.1, 0.3, 0.045]
    rests_on: tray-1
    flavor: vanilla
    icing: pink
  - id: cupcake-4
    category: cupcake
    position: [0.0, 0.3, 0.045]
    rests_on: tray-1
    flavor: vanilla
    icing: pink
  - id: cupcake-5
    category: cupcake
    position: [-0.3, 0.4, 0.045]
    rests_on: tray-1
    flavor: chocolate
  - id: cupcake-6
    category: cupcake
    position: [-0.2, 0.4, 0.045]
    rests_on: tray-1
    flavor: chocolate
  - id: cupcake-7
    category: cupcake
    position: [-0.1, 0.4, 0.045]
    rests_on: tray-1
    flavor: chocolate
  - id: cupcake-8
    category: cupcake
    position: [0.0, 0.4, 0.045]
    rests_on: tray-1
    flavor: chocolate
  - id: cupcake-9
    category: cupcake
    position: [-0.3, 0.5, 0.045]
    rests_on: tray-1
    flavor: lemon
  - id: cupcake-10
    category: cupcake
    position: [-0.2, 0.5, 0.045]
    rests_on: tray-1
    flavor: carrot
  - id: cupcake-11
    category: cupcake
    position: [-0.1, 0.5, 0.045]
    rests_on: tray-1
    flavor: lemon
  - id: cupcake-12
    category: cupcake
    position: [0.0, 0.5, 0.045]
    rests_on: tray-1
    flavor: carrot
  - id: candle-1
    category: candle
    position: [-0.2, 0.4, 0.1]
    rests_on: cupcake-6
  - id: plate-1
    category: plate
    position: [0.35, 0.4, 0.01]
  - id: slice-1
    category: cake slice
    position: [0.32, 0.4, 0.04]
    rests_on: plate-1
  - id: slice-2
    category: cake slice
    position: [0.38, 0.4, 0.04]
    rests_on: plate-1
  - id: tongs-1
    category: tongs
    position: [0.35, 0.15, 0.01]
