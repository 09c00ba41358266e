name: "r2-nonnative-dinner-two"
batch: "reading-r2"
style: "non-native"
description: "Is a dinner table for two persons, one place on left and one place on right. Each person has a plate, on the plate a napkin, and a glass at right of the plate. Between the both places is big pot with the soup, with a lid on it, and a ladle beside, on the right. Behind the pot there is basket with bread rolls, four rolls, and right from the basket a candle what is burning."
requests:
  - text: "a bread roll"
    targets: ["roll-1", "roll-2", "roll-3", "roll-4"]
  - text: "the soup"
    targets: ["pot-1"]
  - text: "the glass on the left"
    targets: ["glass-1"]
  - text: "a napkin"
    targets: ["napkin-1", "napkin-2"]
objects:
  - id: "plate-1"
    category: "plate"
    position: [-0.3, 0.2, 0.01]
  - id: "napkin-1"
    category: "napkin"
    position: [-0.3, 0.2, 0.025]
    rests_on: "plate-1"
  - id: "glass-1"
    category: "glass"
    position: [-0.14, 0.25, 0.06]
  - id: "plate-2"
    category: "plate"
    position: [0.3, 0.2, 0.01]
  - id: "napkin-2"
    category: "napkin"
    position: [0.3, 0.2, 0.025]
    rests_on: "plate-2"
  - id: "glass-2"
    category: "glass"
    position: [0.46, 0.25, 0.06]
  - id: "pot-1"
    category: "pot"
    position: [0.0, 0.45, 0.08]
    contents: "soup"
  - id: "lid-1"
    category: "lid"
    position: [0.0, 0.45, 0.165]
    rests_on: "pot-1"
  - id: "ladle-1"
    category: "ladle"
    position: [0.14, 0.45, 0.01]
  - id: "basket-1"
    category: "basket"
    position: [0.0, 0.72, 0.04]
  - id: "roll-1"
    category: "bread roll"
    position: [-0.04, 0.69, 0.05]
    in: "basket-1"
  - id: "roll-2"
    category: "bread roll"
    position: [0.04, 0.69, 0.05]
    in: "basket-1"
  - id: "roll-3"
    category: "bread roll"
    position: [-0.04, 0.75, 0.05]
    in: "basket-1"
  - id: "roll-4"
    category: "bread roll"
    position: [0.04, 0.75, 0.05]
    in: "basket-1"
  - id: "candle-1"
    category: "candle"
    position: [0.3, 0.72, 0.1]
    state: "lit"
