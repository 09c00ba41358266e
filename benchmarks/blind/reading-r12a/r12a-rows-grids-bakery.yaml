name: r12a-rows-grids-bakery
batch: "reading-r12a"
style: "rows-grids"
description: >
  Two rows of cupcakes on the bakery counter, four in each. The front row, from
  left to right, goes strawberry, strawberry, chocolate, vanilla. The back row
  is all chocolate, and the third one from the left in that row got squashed
  when I put the lid of the display down on it.
requests:
  - text: a chocolate cupcake
    targets: [cupcake-3, cupcake-5, cupcake-6, cupcake-7, cupcake-8]
  - text: the squashed one
    targets: [cupcake-7]
  - text: the vanilla cupcake
    targets: [cupcake-4]
  - text: a strawberry one please
    targets: [cupcake-1, cupcake-2]
  - text: the last one in the back row
    targets: [cupcake-8]
  - text: the second cupcake in the front row
    targets: [cupcake-2]
objects:
  - id: cupcake-1
    category: cupcake
    position: [-0.15, 0.2, 0.04]
    flavor: strawberry
  - id: cupcake-2
    category: cupcake
    position: [-0.05, 0.2, 0.04]
    flavor: strawberry
  - id: cupcake-3
    category: cupcake
    position: [0.05, 0.2, 0.04]
    flavor: chocolate
  - id: cupcake-4
    category: cupcake
    position: [0.15, 0.2, 0.04]
    flavor: vanilla
  - id: cupcake-5
    category: cupcake
    position: [-0.15, 0.32, 0.04]
    flavor: chocolate
  - id: cupcake-6
    category: cupcake
    position: [-0.05, 0.32, 0.04]
    flavor: chocolate
  - id: cupcake-7
    category: cupcake
    position: [0.05, 0.32, 0.04]
    flavor: chocolate
    state: squashed
  - id: cupcake-8
    category: cupcake
    position: [0.15, 0.32, 0.04]
    flavor: chocolate
