name: "r2-brands-counter-drinks"
batch: "reading-r2"
style: "brands"
description: "Drinks and stuff on the kitchen counter. Two cans of Coke at the front on the left, a can of Pepsi next to them, and a Red Bull on its own over on the right. Behind the ones on the left there's a bottle of Heinz ketchup, and next to that a tube of sour cream Pringles and then a jar of Nutella."
requests:
  - text: "a Coke"
    targets: ["can-coke-1", "can-coke-2"]
  - text: "something with caffeine in it"
    targets: ["can-coke-1", "can-coke-2", "can-pepsi", "can-redbull"]
  - text: "the ketchup"
    targets: ["bottle-1"]
  - text: "a Sprite"
    targets: []
objects:
  - id: "can-coke-1"
    category: "can"
    position: [-0.35, 0.2, 0.06]
    brand: "coke"
  - id: "can-coke-2"
    category: "can"
    position: [-0.27, 0.2, 0.06]
    brand: "coke"
  - id: "can-pepsi"
    category: "can"
    position: [-0.18, 0.2, 0.06]
    brand: "pepsi"
  - id: "can-redbull"
    category: "can"
    position: [0.35, 0.2, 0.06]
    brand: "red bull"
  - id: "bottle-1"
    category: "bottle"
    position: [-0.28, 0.5, 0.1]
    brand: "heinz"
    contents: "ketchup"
  - id: "tube-1"
    category: "tube"
    position: [0.0, 0.5, 0.12]
    brand: "pringles"
    flavor: "sour cream"
  - id: "jar-1"
    category: "jar"
    position: [0.2, 0.5, 0.06]
    brand: "nutella"
