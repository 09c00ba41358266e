name: glasses-line
description: >
  Eight glasses stand in a line, alternating short and tall, starting with a short one on
  the left.
requests:
  - text: bring me a glass
    targets: [glass-1, glass-2, glass-3, glass-4, glass-5, glass-6, glass-7, glass-8]
  - text: a tall glass
    targets: [glass-2, glass-4, glass-6, glass-8]
objects:
  - {id: glass-1, category: glass, position: [-0.28, 0.4, 0.06], size: 1, material: glass}
  - {id: glass-2, category: glass, position: [-0.2, 0.4, 0.09], size: 2, material: glass}
  - {id: glass-3, category: glass, position: [-0.12, 0.4, 0.06], size: 1, material: glass}
  - {id: glass-4, category: glass, position: [-0.04, 0.4, 0.09], size: 2, material: glass}
  - {id: glass-5, category: glass, position: [0.04, 0.4, 0.06], size: 1, material: glass}
  - {id: glass-6, category: glass, position: [0.12, 0.4, 0.09], size: 2, material: glass}
  - {id: glass-7, category: glass, position: [0.2, 0.4, 0.06], size: 1, material: glass}
  - {id: glass-8, category: glass, position: [0.28, 0.4, 0.09], size: 2, material: glass}
