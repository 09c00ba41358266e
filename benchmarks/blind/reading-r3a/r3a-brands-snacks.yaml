name: "r3a-brands-snacks"
style: "brands"
batch: "reading-r3a"
description: >
  Movie night snacks on the coffee table: a can of Coke, two cans of Sprite, a
  big bag of Doritos, two Kit Kats and a Snickers. The Coke's next to the
  Doritos on the left, the Sprites are on the right, chocolate in the middle.
requests:
  - text: "a Sprite"
    targets: ["can-2", "can-3"]
  - text: "something chocolatey"
    targets: ["bar-1", "bar-2", "bar-3"]
  - text: "the crisps"
    targets: ["bag-1"]
  - text: "the Coke"
    targets: ["can-1"]
  - text: "a Kit Kat"
    targets: ["bar-1", "bar-2"]
objects:
  - id: "bag-1"
    category: "bag"
    position: [-0.400, 0.400, 0.100]
    brand: "doritos"
  - id: "can-1"
    category: "can"
    position: [-0.200, 0.400, 0.060]
    brand: "coke"
  - id: "bar-1"
    category: "chocolate bar"
    position: [-0.030, 0.400, 0.010]
    brand: "kit kat"
  - id: "bar-2"
    category: "chocolate bar"
    position: [0.030, 0.400, 0.010]
    brand: "kit kat"
  - id: "bar-3"
    category: "chocolate bar"
    position: [0.000, 0.500, 0.010]
    brand: "snickers"
  - id: "can-2"
    category: "can"
    position: [0.300, 0.400, 0.060]
    brand: "sprite"
  - id: "can-3"
    category: "can"
    position: [0.400, 0.400, 0.060]
    brand: "sprite"
