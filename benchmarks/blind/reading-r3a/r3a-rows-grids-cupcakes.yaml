name: "r3a-rows-grids-cupcakes"
style: "rows-grids"
batch: "reading-r3a"
description: >
  The cupcakes are out on the table in a grid, three rows of four. The front row
  are strawberry with pink icing, the middle row chocolate, the back row
  vanilla. The third one from the left in the middle row has a candle stuck in
  it.
requests:
  - text: "a chocolate cupcake"
    targets: ["cake-m1", "cake-m2", "cake-m3", "cake-m4"]
  - text: "the cupcake with the candle"
    targets: ["cake-m3"]
  - text: "a vanilla one"
    targets: ["cake-b1", "cake-b2", "cake-b3", "cake-b4"]
  - text: "the front left cupcake"
    targets: ["cake-f1"]
  - text: "a lemon cupcake"
    targets: []
objects:
  - id: "cake-f1"
    category: "cupcake"
    position: [-0.150, 0.200, 0.030]
    flavor: "strawberry"
    color: "pink"
  - id: "cake-f2"
    category: "cupcake"
    position: [-0.050, 0.200, 0.030]
    flavor: "strawberry"
    color: "pink"
  - id: "cake-f3"
    category: "cupcake"
    position: [0.050, 0.200, 0.030]
    flavor: "strawberry"
    color: "pink"
  - id: "cake-f4"
    category: "cupcake"
    position: [0.150, 0.200, 0.030]
    flavor: "strawberry"
    color: "pink"
  - id: "cake-m1"
    category: "cupcake"
    position: [-0.150, 0.350, 0.030]
    flavor: "chocolate"
  - id: "cake-m2"
    category: "cupcake"
    position: [-0.050, 0.350, 0.030]
    flavor: "chocolate"
  - id: "cake-m3"
    category: "cupcake"
    position: [0.050, 0.350, 0.030]
    flavor: "chocolate"
  - id: "cake-m4"
    category: "cupcake"
    position: [0.150, 0.350, 0.030]
    flavor: "chocolate"
  - id: "cake-b1"
    category: "cupcake"
    position: [-0.150, 0.500, 0.030]
    flavor: "vanilla"
  - id: "cake-b2"
    category: "cupcake"
    position: [-0.050, 0.500, 0.030]
    flavor: "vanilla"
  - id: "cake-b3"
    category: "cupcake"
    position: [0.050, 0.500, 0.030]
    flavor: "vanilla"
  - id: "cake-b4"
    category: "cupcake"
    position: [0.150, 0.500, 0.030]
    flavor: "vanilla"
  - id: "candle-1"
    category: "candle"
    position: [0.050, 0.350, 0.090]
    rests_on: "cake-m3"
