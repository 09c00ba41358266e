name: r8b-rows-grids-paints
batch: "reading-r8b"
style: "rows-grids"
description: >
  On the craft table the paint pots are set out in a grid, three rows of four.
  The front row is all blues, going from light on the left to dark on the
  right. Middle row, left to right: red, orange, yellow, and a pink that has
  nearly run out. The back row is black, white, white, brown, and the first
  white has lost its lid. Off to the right there's a jar of water for rinsing
  and an old rag.
requests:
  - text: the darkest blue
    targets: [pot-f4]
  - text: white paint
    targets: [pot-b2, pot-b3]
  - text: the pot with no lid
    targets: [pot-b2]
  - text: the third pot in the middle row
    targets: [pot-m3]
  - text: a blue
    targets: [pot-f1, pot-f2, pot-f3, pot-f4]
  - text: the water jar
    targets: [jar-1]
  - text: the green paint
    targets: []
objects:
  - id: pot-f1
    category: paint pot
    color: blue
    darkness: 1
    position: [-0.25, 0.15, 0.03]
  - id: pot-f2
    category: paint pot
    color: blue
    darkness: 2
    position: [-0.15, 0.15, 0.03]
  - id: pot-f3
    category: paint pot
    color: blue
    darkness: 3
    position: [-0.05, 0.15, 0.03]
  - id: pot-f4
    category: paint pot
    color: blue
    darkness: 4
    position: [0.05, 0.15, 0.03]
  - id: pot-m1
    category: paint pot
    color: red
    position: [-0.25, 0.25, 0.03]
  - id: pot-m2
    category: paint pot
    color: orange
    position: [-0.15, 0.25, 0.03]
  - id: pot-m3
    category: paint pot
    color: yellow
    position: [-0.05, 0.25, 0.03]
  - id: pot-m4
    category: paint pot
    color: pink
    state: nearly run out
    position: [0.05, 0.25, 0.03]
  - id: pot-b1
    category: paint pot
    color: black
    position: [-0.25, 0.35, 0.03]
  - id: pot-b2
    category: paint pot
    color: white
    state: lid missing
    position: [-0.15, 0.35, 0.03]
  - id: pot-b3
    category: paint pot
    color: white
    position: [-0.05, 0.35, 0.03]
  - id: pot-b4
    category: paint pot
    color: brown
    position: [0.05, 0.35, 0.03]
  - id: jar-1
    category: jar
    contents: water
    position: [0.35, 0.3, 0.06]
  - id: rag-1
    category: rag
    age: old
    position: [0.45, 0.15, 0.01]
