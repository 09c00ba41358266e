name: r10b-rows-grids-kids-room
batch: "reading-r10b"
style: "rows-grids"
description: >
  Six toy cars parked on the play table in two lines, like a car park. The
  back line, left to right, is red, blue, red. The front line is yellow, a
  white police car, and a blue truck with one wheel missing. Off to the right
  there are four alphabet blocks in a row spelling BOAT.
requests:
  - text: a red car
    targets: [car-1, car-3]
  - text: the one with the missing wheel
    targets: [car-6]
  - text: the block with the A on it
    targets: [block-3]
  - text: the last block
    targets: [block-4]
  - text: the police car
    targets: [car-5]
  - text: the green car
    targets: []
  - text: something blue
    targets: [car-2, car-6]
objects:
  - id: car-1
    category: toy car
    position: [-0.35, 0.5, 0.02]
    color: red
  - id: car-2
    category: toy car
    position: [-0.25, 0.5, 0.02]
    color: blue
  - id: car-3
    category: toy car
    position: [-0.15, 0.5, 0.02]
    color: red
  - id: car-4
    category: toy car
    position: [-0.35, 0.35, 0.02]
    color: yellow
  - id: car-5
    category: toy car
    position: [-0.25, 0.35, 0.02]
    color: white
    kind: police car
  - id: car-6
    category: toy car
    position: [-0.15, 0.35, 0.025]
    color: blue
    kind: truck
    state: wheel missing
  - id: block-1
    category: block
    position: [0.15, 0.4, 0.025]
    letter: b
  - id: block-2
    category: block
    position: [0.21, 0.4, 0.025]
    letter: o
  - id: block-3
    category: block
    position: [0.27, 0.4, 0.025]
    letter: a
  - id: block-4
    category: block
    position: [0.33, 0.4, 0.025]
    letter: t
