name: r5b-rows-grids-bakery-counter
batch: "reading-r5b"
style: "rows-grids"
description: >
  Twelve cupcakes on the bakery counter, set out in three rows of four. The
  front row is all vanilla and the middle row is all chocolate. The back row,
  left to right: strawberry, strawberry, lemon, lemon. The second cupcake in the
  middle row is the only one with sprinkles.
requests:
  - text: a chocolate cupcake
    targets: [cupcake-5, cupcake-6, cupcake-7, cupcake-8]
  - text: a lemon one
    targets: [cupcake-11, cupcake-12]
  - text: the one with sprinkles
    targets: [cupcake-6]
  - text: the front left cupcake
    targets: [cupcake-1]
  - text: a vanilla cupcake
    targets: [cupcake-1, cupcake-2, cupcake-3, cupcake-4]
  - text: a blueberry cupcake
    targets: []
  - text: the first strawberry one in the back row
    targets: [cupcake-9]
objects:
  - {id: cupcake-1, category: cupcake, position: [-0.18, 0.15, 0.04], flavor: vanilla}
  - {id: cupcake-2, category: cupcake, position: [-0.06, 0.15, 0.04], flavor: vanilla}
  - {id: cupcake-3, category: cupcake, position: [0.06, 0.15, 0.04], flavor: vanilla}
  - {id: cupcake-4, category: cupcake, position: [0.18, 0.15, 0.04], flavor: vanilla}
  - {id: cupcake-5, category: cupcake, position: [-0.18, 0.27, 0.04], flavor: chocolate}
  - {id: cupcake-6, category: cupcake, position: [-0.06, 0.27, 0.04], flavor: chocolate, topping: sprinkles}
  - {id: cupcake-7, category: cupcake, position: [0.06, 0.27, 0.04], flavor: chocolate}
  - {id: cupcake-8, category: cupcake, position: [0.18, 0.27, 0.04], flavor: chocolate}
  - {id: cupcake-9, category: cupcake, position: [-0.18, 0.39, 0.04], flavor: strawberry}
  - {id: cupcake-10, category: cupcake, position: [-0.06, 0.39, 0.04], flavor: strawberry}
  - {id: cupcake-11, category: cupcake, position: [0.06, 0.39, 0.04], flavor: lemon}
  - {id: cupcake-12, category: cupcake, position: [0.18, 0.39, 0.04], flavor: lemon}
