name: "r2-brands-kids-lego"
batch: "reading-r2"
style: "brands"
description: "The kids' play table: in the middle a half-built Lego fire station, with a tub of Lego bricks to its left. Three Hot Wheels cars are lined up along the front - blue, blue, orange, from left to right. At the back there's a Barbie doll with a Rubik's cube next to her, on her right, and two pots of Play-Doh, one red and one green."
requests:
  - text: "the orange car"
    targets: ["car-3"]
  - text: "a blue Hot Wheels"
    targets: ["car-1", "car-2"]
  - text: "some Play-Doh"
    targets: ["pot-red", "pot-green"]
  - text: "the Lego bricks"
    targets: ["tub-1"]
objects:
  - id: "station-1"
    category: "fire station"
    position: [0.0, 0.42, 0.08]
    brand: "lego"
    state: "half-built"
  - id: "tub-1"
    category: "tub"
    position: [-0.25, 0.42, 0.07]
    brand: "lego"
    contents: "brick"
  - id: "car-1"
    category: "toy car"
    position: [-0.1, 0.15, 0.015]
    brand: "hot wheels"
    color: "blue"
  - id: "car-2"
    category: "toy car"
    position: [0.0, 0.15, 0.015]
    brand: "hot wheels"
    color: "blue"
  - id: "car-3"
    category: "toy car"
    position: [0.1, 0.15, 0.015]
    brand: "hot wheels"
    color: "orange"
  - id: "doll-1"
    category: "doll"
    position: [-0.2, 0.72, 0.02]
    brand: "barbie"
  - id: "cube-1"
    category: "cube"
    position: [-0.05, 0.72, 0.03]
    brand: "rubik's"
  - id: "pot-red"
    category: "pot"
    position: [0.15, 0.72, 0.035]
    brand: "play-doh"
    color: "red"
  - id: "pot-green"
    category: "pot"
    position: [0.25, 0.72, 0.035]
    brand: "play-doh"
    color: "green"
