name: r1-digits-party-plates
batch: reading-r1
style: digits
description: "10 paper plates in two stacks of 5, one stack on the left and one on the right. A pair of candles between the stacks, and 3 party hats behind them."
requests:
  - text: "the top plate of the left stack"
    targets: ["plate-l5"]
  - text: "a candle"
    targets: ["candle-1", "candle-2"]
  - text: "a party hat"
    targets: ["hat-1", "hat-2", "hat-3"]
  - text: "a paper plate"
    targets: ["plate-l1", "plate-l2", "plate-l3", "plate-l4", "plate-l5", "plate-r1", "plate-r2", "plate-r3", "plate-r4", "plate-r5"]
objects:
  - {id: "plate-l1", category: "paper plate", position: [-0.2, 0.4, 0.002]}
  - {id: "plate-l2", category: "paper plate", position: [-0.2, 0.4, 0.006], rests_on: "plate-l1"}
  - {id: "plate-l3", category: "paper plate", position: [-0.2, 0.4, 0.01], rests_on: "plate-l2"}
  - {id: "plate-l4", category: "paper plate", position: [-0.2, 0.4, 0.014], rests_on: "plate-l3"}
  - {id: "plate-l5", category: "paper plate", position: [-0.2, 0.4, 0.018], rests_on: "plate-l4"}
  - {id: "plate-r1", category: "paper plate", position: [0.2, 0.4, 0.002]}
  - {id: "plate-r2", category: "paper plate", position: [0.2, 0.4, 0.006], rests_on: "plate-r1"}
  - {id: "plate-r3", category: "paper plate", position: [0.2, 0.4, 0.01], rests_on: "plate-r2"}
  - {id: "plate-r4", category: "paper plate", position: [0.2, 0.4, 0.014], rests_on: "plate-r3"}
  - {id: "plate-r5", category: "paper plate", position: [0.2, 0.4, 0.018], rests_on: "plate-r4"}
  - {id: "candle-1", category: "candle", position: [-0.04, 0.4, 0.05]}
  - {id: "candle-2", category: "candle", position: [0.04, 0.4, 0.05]}
  - {id: "hat-1", category: "party hat", position: [-0.15, 0.62, 0.07]}
  - {id: "hat-2", category: "party hat", position: [0.0, 0.62, 0.07]}
  - {id: "hat-3", category: "party hat", position: [0.15, 0.62, 0.07]}
