name: r8a-non-native-kitchen
batch: "reading-r8a"
style: "non-native"
description: >
  In kitchen table we have the fruits bowl with four apples and one banana inside, the banana is
  very yellow already. Near of the bowl two glasses, the one is full with water, the other one is
  empty. Bread is lying on wood board, and beside is the knife for bread. Also salt shaker, pepper
  shaker. The teapot stay at back, I think is not hot anymore.
requests:
  - text: an apple for me
    targets: [apple-1, apple-2, apple-3, apple-4]
  - text: the banana
    targets: [banana-1]
  - text: the empty glass
    targets: [glass-2]
  - text: a glass
    targets: [glass-1, glass-2]
  - text: pass me the board
    targets: [board-1]
  - text: bring the teapot
    targets: [teapot-1]
objects:
  - {id: bowl-1, category: bowl, position: [-0.20, 0.40, 0.05], kind: fruit}
  - {id: apple-1, category: apple, position: [-0.24, 0.38, 0.06], in: bowl-1}
  - {id: apple-2, category: apple, position: [-0.16, 0.38, 0.06], in: bowl-1}
  - {id: apple-3, category: apple, position: [-0.22, 0.44, 0.06], in: bowl-1}
  - {id: apple-4, category: apple, position: [-0.18, 0.44, 0.06], in: bowl-1}
  - {id: banana-1, category: banana, position: [-0.20, 0.41, 0.09], in: bowl-1, color: yellow}
  - {id: glass-1, category: glass, position: [0.00, 0.35, 0.06], contents: water, state: full}
  - {id: glass-2, category: glass, position: [0.08, 0.35, 0.06], state: empty}
  - {id: board-1, category: board, position: [0.30, 0.25, 0.01], material: wood}
  - {id: bread-1, category: bread, position: [0.30, 0.25, 0.06], rests_on: board-1}
  - {id: knife-1, category: knife, position: [0.45, 0.25, 0.01], kind: bread}
  - {id: salt-shaker-1, category: salt shaker, position: [0.10, 0.55, 0.04]}
  - {id: pepper-shaker-1, category: pepper shaker, position: [0.15, 0.55, 0.04]}
  - {id: teapot-1, category: teapot, position: [0.00, 0.72, 0.08], state: not hot}
