name: "r3a-digits-party"
style: "digits"
batch: "reading-r3a"
description: >
  Kids' party table: 8 paper cups along the front, 4 red and 4 blue, red ones on
  the left. 2 bottles of lemonade at the back. 1 birthday cake in the middle
  with 6 candles on it, and 1 cake knife just right of the cake.
requests:
  - text: "a red cup"
    targets: ["cup-1", "cup-2", "cup-3", "cup-4"]
  - text: "a blue cup"
    targets: ["cup-5", "cup-6", "cup-7", "cup-8"]
  - text: "some lemonade"
    targets: ["bottle-1", "bottle-2"]
  - text: "one of the candles"
    targets: ["candle-1", "candle-2", "candle-3", "candle-4", "candle-5", "candle-6"]
  - text: "the knife"
    targets: ["knife-1"]
objects:
  - id: "cup-1"
    category: "cup"
    position: [-0.450, 0.250, 0.050]
    color: "red"
    material: "paper"
  - id: "cup-2"
    category: "cup"
    position: [-0.400, 0.250, 0.050]
    color: "red"
    material: "paper"
  - id: "cup-3"
    category: "cup"
    position: [-0.350, 0.250, 0.050]
    color: "red"
    material: "paper"
  - id: "cup-4"
    category: "cup"
    position: [-0.300, 0.250, 0.050]
    color: "red"
    material: "paper"
  - id: "cup-5"
    category: "cup"
    position: [0.300, 0.250, 0.050]
    color: "blue"
    material: "paper"
  - id: "cup-6"
    category: "cup"
    position: [0.350, 0.250, 0.050]
    color: "blue"
    material: "paper"
  - id: "cup-7"
    category: "cup"
    position: [0.400, 0.250, 0.050]
    color: "blue"
    material: "paper"
  - id: "cup-8"
    category: "cup"
    position: [0.450, 0.250, 0.050]
    color: "blue"
    material: "paper"
  - id: "bottle-1"
    category: "bottle"
    position: [-0.100, 0.800, 0.150]
    contents: "lemonade"
  - id: "bottle-2"
    category: "bottle"
    position: [0.100, 0.800, 0.150]
    contents: "lemonade"
  - id: "cake-1"
    category: "cake"
    position: [0.000, 0.450, 0.050]
    kind: "birthday"
  - id: "candle-1"
    category: "candle"
    position: [0.060, 0.450, 0.130]
    rests_on: "cake-1"
  - id: "candle-2"
    category: "candle"
    position: [0.030, 0.502, 0.130]
    rests_on: "cake-1"
  - id: "candle-3"
    category: "candle"
    position: [-0.030, 0.502, 0.130]
    rests_on: "cake-1"
  - id: "candle-4"
    category: "candle"
    position: [-0.060, 0.450, 0.130]
    rests_on: "cake-1"
  - id: "candle-5"
    category: "candle"
    position: [-0.030, 0.398, 0.130]
    rests_on: "cake-1"
  - id: "candle-6"
    category: "candle"
    position: [0.030, 0.398, 0.130]
    rests_on: "cake-1"
  - id: "knife-1"
    category: "knife"
    position: [0.180, 0.450, 0.005]
    kind: "cake"
