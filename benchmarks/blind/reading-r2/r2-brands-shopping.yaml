name: "r2-brands-shopping"
batch: "reading-r2"
style: "brands"
description: "The shopping's unpacked on the kitchen table. Along the front, six tins of Heinz baked beans in a row. Behind them, four jars: two of Nutella on the left, then a Marmite, then a jar of Hellmann's mayonnaise. At the back, from left to right, a box of Kellogg's Corn Flakes, a box of PG Tips tea bags and a bottle of Heinz ketchup. Two bars of Cadbury Dairy Milk are lying on the right, next to the beans."
requests:
  - text: "a tin of beans"
    targets: ["tin-1", "tin-2", "tin-3", "tin-4", "tin-5", "tin-6"]
  - text: "the Marmite"
    targets: ["jar-marmite"]
  - text: "some Nutella"
    targets: ["jar-nut-1", "jar-nut-2"]
  - text: "the cornflakes"
    targets: ["box-cf"]
objects:
  - id: "tin-1"
    category: "tin"
    position: [-0.3, 0.2, 0.055]
    brand: "heinz"
    contents: "baked bean"
  - id: "tin-2"
    category: "tin"
    position: [-0.21, 0.2, 0.055]
    brand: "heinz"
    contents: "baked bean"
  - id: "tin-3"
    category: "tin"
    position: [-0.12, 0.2, 0.055]
    brand: "heinz"
    contents: "baked bean"
  - id: "tin-4"
    category: "tin"
    position: [-0.03, 0.2, 0.055]
    brand: "heinz"
    contents: "baked bean"
  - id: "tin-5"
    category: "tin"
    position: [0.06, 0.2, 0.055]
    brand: "heinz"
    contents: "baked bean"
  - id: "tin-6"
    category: "tin"
    position: [0.15, 0.2, 0.055]
    brand: "heinz"
    contents: "baked bean"
  - id: "jar-nut-1"
    category: "jar"
    position: [-0.28, 0.42, 0.07]
    brand: "nutella"
  - id: "jar-nut-2"
    category: "jar"
    position: [-0.16, 0.42, 0.07]
    brand: "nutella"
  - id: "jar-marmite"
    category: "jar"
    position: [-0.04, 0.42, 0.05]
    brand: "marmite"
  - id: "jar-mayo"
    category: "jar"
    position: [0.08, 0.42, 0.08]
    brand: "hellmann's"
    contents: "mayonnaise"
  - id: "box-cf"
    category: "box"
    position: [-0.25, 0.7, 0.15]
    brand: "kellogg's"
    contents: "corn flakes"
  - id: "box-tea"
    category: "box"
    position: [0.0, 0.7, 0.06]
    brand: "pg tips"
    contents: "tea bag"
  - id: "bottle-ketchup"
    category: "bottle"
    position: [0.2, 0.7, 0.1]
    brand: "heinz"
    contents: "ketchup"
  - id: "bar-1"
    category: "chocolate bar"
    position: [0.35, 0.2, 0.005]
    brand: "cadbury"
    product: "dairy milk"
  - id: "bar-2"
    category: "chocolate bar"
    position: [0.35, 0.27, 0.005]
    brand: "cadbury"
    product: "dairy milk"
