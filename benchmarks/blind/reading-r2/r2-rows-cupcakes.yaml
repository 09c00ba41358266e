name: "r2-rows-cupcakes"
batch: "reading-r2"
style: "rows-grids"
description: "Twenty-four cupcakes on the dining table in a grid, four rows of six. Front row vanilla, second row chocolate, third row strawberry, and the back row lemon. In every row the two on the ends have sprinkles on top. There's a cake knife beside the grid on the right."
requests:
  - text: "a chocolate cupcake"
    targets: ["cc-r2c1", "cc-r2c2", "cc-r2c3", "cc-r2c4", "cc-r2c5", "cc-r2c6"]
  - text: "a lemon cupcake with sprinkles"
    targets: ["cc-r4c1", "cc-r4c6"]
  - text: "the cupcake at the front on the left"
    targets: ["cc-r1c1"]
  - text: "a strawberry one without sprinkles"
    targets: ["cc-r3c2", "cc-r3c3", "cc-r3c4", "cc-r3c5"]
objects:
  - id: "cc-r1c1"
    category: "cupcake"
    position: [-0.25, 0.2, 0.03]
    flavor: "vanilla"
    topping: "sprinkles"
  - id: "cc-r1c2"
    category: "cupcake"
    position: [-0.15, 0.2, 0.03]
    flavor: "vanilla"
  - id: "cc-r1c3"
    category: "cupcake"
    position: [-0.05, 0.2, 0.03]
    flavor: "vanilla"
  - id: "cc-r1c4"
    category: "cupcake"
    position: [0.05, 0.2, 0.03]
    flavor: "vanilla"
  - id: "cc-r1c5"
    category: "cupcake"
    position: [0.15, 0.2, 0.03]
    flavor: "vanilla"
  - id: "cc-r1c6"
    category: "cupcake"
    position: [0.25, 0.2, 0.03]
    flavor: "vanilla"
    topping: "sprinkles"
  - id: "cc-r2c1"
    category: "cupcake"
    position: [-0.25, 0.3, 0.03]
    flavor: "chocolate"
    topping: "sprinkles"
  - id: "cc-r2c2"
    category: "cupcake"
    position: [-0.15, 0.3, 0.03]
    flavor: "chocolate"
  - id: "cc-r2c3"
    category: "cupcake"
    position: [-0.05, 0.3, 0.03]
    flavor: "chocolate"
  - id: "cc-r2c4"
    category: "cupcake"
    position: [0.05, 0.3, 0.03]
    flavor: "chocolate"
  - id: "cc-r2c5"
    category: "cupcake"
    position: [0.15, 0.3, 0.03]
    flavor: "chocolate"
  - id: "cc-r2c6"
    category: "cupcake"
    position: [0.25, 0.3, 0.03]
    flavor: "chocolate"
    topping: "sprinkles"
  - id: "cc-r3c1"
    category: "cupcake"
    position: [-0.25, 0.4, 0.03]
    flavor: "strawberry"
    topping: "sprinkles"
  - id: "cc-r3c2"
    category: "cupcake"
    position: [-0.15, 0.4, 0.03]
    flavor: "strawberry"
  - id: "cc-r3c3"
    category: "cupcake"
    position: [-0.05, 0.4, 0.03]
    flavor: "strawberry"
  - id: "cc-r3c4"
    category: "cupcake"
    position: [0.05, 0.4, 0.03]
    flavor: "strawberry"
  - id: "cc-r3c5"
    category: "cupcake"
    position: [0.15, 0.4, 0.03]
    flavor: "strawberry"
  - id: "cc-r3c6"
    category: "cupcake"
    position: [0.25, 0.4, 0.03]
    flavor: "strawberry"
    topping: "sprinkles"
  - id: "cc-r4c1"
    category: "cupcake"
    position: [-0.25, 0.5, 0.03]
    flavor: "lemon"
    topping: "sprinkles"
  - id: "cc-r4c2"
    category: "cupcake"
    position: [-0.15, 0.5, 0.03]
    flavor: "lemon"
  - id: "cc-r4c3"
    category: "cupcake"
    position: [-0.05, 0.5, 0.03]
    flavor: "lemon"
  - id: "cc-r4c4"
    category: "cupcake"
    position: [0.05, 0.5, 0.03]
    flavor: "lemon"
  - id: "cc-r4c5"
    category: "cupcake"
    position: [0.15, 0.5, 0.03]
    flavor: "lemon"
  - id: "cc-r4c6"
    category: "cupcake"
    position: [0.25, 0.5, 0.03]
    flavor: "lemon"
    topping: "sprinkles"
  - id: "knife-1"
    category: "cake knife"
    position: [0.45, 0.35, 0.01]
