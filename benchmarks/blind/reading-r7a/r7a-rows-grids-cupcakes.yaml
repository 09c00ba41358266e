name: r7a-rows-grids-cupcakes
batch: "reading-r7a"
style: "rows-grids"
description: >
  There's a tray on the bakery counter with cupcakes in two rows of three.
  The front row is chocolate and the back row is vanilla.
  The middle one in the back row has a candle stuck in it, and the front right one has sprinkles.
  A little price card stands to the left of the tray.
requests:
  - text: a chocolate cupcake
    targets: [cupcake-1, cupcake-2, cupcake-3]
  - text: the one with sprinkles
    targets: [cupcake-3]
  - text: the vanilla one with the candle
    targets: [cupcake-5]
  - text: I'll have a vanilla one
    targets: [cupcake-4, cupcake-5, cupcake-6]
  - text: the back left one
    targets: [cupcake-4]
  - text: can you pass me the price card
    targets: [card-1]
objects:
  - id: tray-1
    category: tray
    position: [0.05, 0.40, 0.01]
  - id: cupcake-1
    category: cupcake
    flavor: chocolate
    position: [-0.05, 0.34, 0.04]
    rests_on: tray-1
  - id: cupcake-2
    category: cupcake
    flavor: chocolate
    position: [0.05, 0.34, 0.04]
    rests_on: tray-1
  - id: cupcake-3
    category: cupcake
    flavor: chocolate
    topping: sprinkles
    position: [0.15, 0.34, 0.04]
    rests_on: tray-1
  - id: cupcake-4
    category: cupcake
    flavor: vanilla
    position: [-0.05, 0.46, 0.04]
    rests_on: tray-1
  - id: cupcake-5
    category: cupcake
    flavor: vanilla
    position: [0.05, 0.46, 0.04]
    rests_on: tray-1
  - id: candle-1
    category: candle
    position: [0.05, 0.46, 0.08]
    in: cupcake-5
  - id: cupcake-6
    category: cupcake
    flavor: vanilla
    position: [0.15, 0.46, 0.04]
    rests_on: tray-1
  - id: card-1
    category: price card
    position: [-0.25, 0.40, 0.04]
