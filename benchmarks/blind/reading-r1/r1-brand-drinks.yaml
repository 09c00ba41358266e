name: r1-brand-drinks
batch: reading-r1
style: brands
description: "On the kitchen table: a can of Coke, two cans of Pepsi, a Red Bull, and a bottle of Heinz ketchup behind them."
requests:
  - text: "a Pepsi"
    targets: ["can-pepsi-1", "can-pepsi-2"]
  - text: "grab me a can"
    targets: ["can-coke", "can-pepsi-1", "can-pepsi-2", "can-redbull"]
  - text: "the ketchup"
    targets: ["bottle-ketchup"]
  - text: "a Sprite"
    targets: []
objects:
  - {id: "can-coke", category: "can", position: [-0.2, 0.35, 0.06], brand: "coke"}
  - {id: "can-pepsi-1", category: "can", position: [-0.08, 0.35, 0.06], brand: "pepsi"}
  - {id: "can-pepsi-2", category: "can", position: [0.02, 0.35, 0.06], brand: "pepsi"}
  - {id: "can-redbull", category: "can", position: [0.14, 0.35, 0.06], brand: "red bull"}
  - {id: "bottle-ketchup", category: "bottle", position: [0.0, 0.55, 0.1], brand: "heinz", contents: "ketchup"}
