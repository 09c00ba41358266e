name: toy-cars
description: >
  Five toy cars are scattered on the table: a big red car at the front left, a small red
  car at the front, a big blue car at the back, a small green car on the right and a big
  yellow car at the back right.
requests:
  - text: give me a toy car
    targets: [car-1, car-2, car-3, car-4, car-5]
  - text: the red car
    targets: [car-1, car-2]
objects:
  - {id: car-1, category: toy car, position: [-0.2, 0.3, 0.02], color: red, size: 2}
  - {id: car-2, category: toy car, position: [0.05, 0.33, 0.02], color: red, size: 1}
  - {id: car-3, category: toy car, position: [-0.1, 0.5, 0.02], color: blue, size: 2}
  - {id: car-4, category: toy car, position: [0.2, 0.45, 0.02], color: green, size: 1}
  - {id: car-5, category: toy car, position: [0.12, 0.58, 0.02], color: yellow, size: 2}
