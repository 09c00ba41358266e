name: r5a-rows-grids-bakery
batch: "reading-r5a"
style: "rows-grids"
description: >
  The cupcakes are laid out on the counter in three rows of four. The front
  row is vanilla, the middle row strawberry and the back row chocolate. The
  third one from the left in the middle row has no icing, it got missed.
  Along the right edge there's a line of three jars, front to back:
  sprinkles, sugar, flour.
requests:
  - text: a chocolate cupcake
    targets: [cupcake-b1, cupcake-b2, cupcake-b3, cupcake-b4]
  - text: the cupcake with no icing
    targets: [cupcake-m3]
  - text: the second cupcake from the left in the front row
    targets: [cupcake-f2]
  - text: pass me the flour
    targets: [jar-3]
  - text: a strawberry one
    targets: [cupcake-m1, cupcake-m2, cupcake-m3, cupcake-m4]
  - text: the jar nearest me
    targets: [jar-1]
objects:
  - {id: cupcake-f1, category: cupcake, position: [-0.35, 0.15, 0.04], flavor: vanilla}
  - {id: cupcake-f2, category: cupcake, position: [-0.25, 0.15, 0.04], flavor: vanilla}
  - {id: cupcake-f3, category: cupcake, position: [-0.15, 0.15, 0.04], flavor: vanilla}
  - {id: cupcake-f4, category: cupcake, position: [-0.05, 0.15, 0.04], flavor: vanilla}
  - {id: cupcake-m1, category: cupcake, position: [-0.35, 0.25, 0.04], flavor: strawberry}
  - {id: cupcake-m2, category: cupcake, position: [-0.25, 0.25, 0.04], flavor: strawberry}
  - {id: cupcake-m3, category: cupcake, position: [-0.15, 0.25, 0.04], flavor: strawberry, icing: none}
  - {id: cupcake-m4, category: cupcake, position: [-0.05, 0.25, 0.04], flavor: strawberry}
  - {id: cupcake-b1, category: cupcake, position: [-0.35, 0.35, 0.04], flavor: chocolate}
  - {id: cupcake-b2, category: cupcake, position: [-0.25, 0.35, 0.04], flavor: chocolate}
  - {id: cupcake-b3, category: cupcake, position: [-0.15, 0.35, 0.04], flavor: chocolate}
  - {id: cupcake-b4, category: cupcake, position: [-0.05, 0.35, 0.04], flavor: chocolate}
  - {id: jar-1, category: jar, position: [0.50, 0.15, 0.06], contents: sprinkles}
  - {id: jar-2, category: jar, position: [0.50, 0.30, 0.06], contents: sugar}
  - {id: jar-3, category: jar, position: [0.50, 0.45, 0.06], contents: flour}
