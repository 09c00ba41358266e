name: r14a-rows-grids-cupcakes
batch: "reading-r14a"
style: "rows-grids"
description: >
  Bakery counter. One tray of cupcakes, three rows of four. The front row is
  all chocolate, the middle row is vanilla, and the back row is lemon except
  the last one on the right, which is raspberry. The second one in the front
  row didn't get any frosting.
requests:
  - text: a chocolate cupcake
    targets: [cake-f1, cake-f2, cake-f3, cake-f4]
  - text: one of the lemon ones
    targets: [cake-b1, cake-b2, cake-b3]
  - text: the raspberry cupcake
    targets: [cake-b4]
  - text: the one with no frosting
    targets: [cake-f2]
  - text: the leftmost vanilla one
    targets: [cake-m1]
  - text: a chocolate one with frosting on
    targets: [cake-f1, cake-f3, cake-f4]
objects:
  - id: tray-1
    category: tray
    position: [0.0, 0.28, 0.01]
  - id: cake-f1
    category: cupcake
    position: [-0.12, 0.2, 0.04]
    in: tray-1
    flavor: chocolate
  - id: cake-f2
    category: cupcake
    position: [-0.04, 0.2, 0.04]
    in: tray-1
    flavor: chocolate
    frosting: none
  - id: cake-f3
    category: cupcake
    position: [0.04, 0.2, 0.04]
    in: tray-1
    flavor: chocolate
  - id: cake-f4
    category: cupcake
    position: [0.12, 0.2, 0.04]
    in: tray-1
    flavor: chocolate
  - id: cake-m1
    category: cupcake
    position: [-0.12, 0.28, 0.04]
    in: tray-1
    flavor: vanilla
  - id: cake-m2
    category: cupcake
    position: [-0.04, 0.28, 0.04]
    in: tray-1
    flavor: vanilla
  - id: cake-m3
    category: cupcake
    position: [0.04, 0.28, 0.04]
    in: tray-1
    flavor: vanilla
  - id: cake-m4
    category: cupcake
    position: [0.12, 0.28, 0.04]
    in: tray-1
    flavor: vanilla
  - id: cake-b1
    category: cupcake
    position: [-0.12, 0.36, 0.04]
    in: tray-1
    flavor: lemon
  - id: cake-b2
    category: cupcake
    position: [-0.04, 0.36, 0.04]
    in: tray-1
    flavor: lemon
  - id: cake-b3
    category: cupcake
    position: [0.04, 0.36, 0.04]
    in: tray-1
    flavor: lemon
  - id: cake-b4
    category: cupcake
    position: [0.12, 0.36, 0.04]
    in: tray-1
    flavor: raspberry
