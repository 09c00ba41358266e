name: r14a-rows-grids-toy-cars
batch: "reading-r14a"
style: "rows-grids"
description: >
  On the kids' room table the toy cars are all lined up in two rows. Front
  row, left to right: a red car, a blue car, a red truck, then a yellow bus.
  The back row is three police cars, and the middle one of those has lost a
  wheel. A fire engine is parked on its own at the far right.
requests:
  - text: a red one from the front row
    targets: [car-1, truck-1]
  - text: the police car with the missing wheel
    targets: [car-4]
  - text: a police car
    targets: [car-3, car-4, car-5]
  - text: the bus
    targets: [bus-1]
  - text: the second one in the front row
    targets: [car-2]
  - text: a car
    targets: [car-1, car-2, car-3, car-4, car-5]
  - text: the fire engine
    targets: [engine-1]
objects:
  - id: car-1
    category: car
    position: [-0.30, 0.20, 0.02]
    color: red
  - id: car-2
    category: car
    position: [-0.18, 0.20, 0.02]
    color: blue
  - id: truck-1
    category: truck
    position: [-0.06, 0.20, 0.025]
    color: red
  - id: bus-1
    category: bus
    position: [0.08, 0.20, 0.03]
    color: yellow
  - id: car-3
    category: car
    position: [-0.25, 0.35, 0.02]
    kind: police
  - id: car-4
    category: car
    position: [-0.12, 0.35, 0.02]
    kind: police
    state: missing a wheel
  - id: car-5
    category: car
    position: [0.01, 0.35, 0.02]
    kind: police
  - id: engine-1
    category: fire engine
    position: [0.45, 0.28, 0.03]
