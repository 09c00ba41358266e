name: r5a-stacks-piles-workshop
batch: "reading-r5a"
style: "stacks-piles"
description: >
  On the workbench there's a little stack of offcuts: three boards, oak at the
  bottom, then pine, and a painted one on top. Beside that, two paint tins
  stacked up, white on the bottom and blue on top, with a brush laid across
  the lid of the blue one. Further right, three sheets of sandpaper piled up,
  coarse, medium and fine from the bottom up. A clamp lies on its own at the
  front.
requests:
  - text: the fine sandpaper
    targets: [sheet-3]
  - text: a sheet of sandpaper
    targets: [sheet-1, sheet-2, sheet-3]
  - text: the oak board
    targets: [board-1]
  - text: the white paint
    targets: [tin-1]
  - text: hand me the brush
    targets: [brush-1]
  - text: a board
    targets: [board-1, board-2, board-3]
  - text: the clamp
    targets: [clamp-1]
objects:
  - {id: board-1, category: board, position: [-0.40, 0.45, 0.01], material: oak}
  - {id: board-2, category: board, position: [-0.40, 0.45, 0.03], rests_on: board-1, material: pine}
  - {id: board-3, category: board, position: [-0.40, 0.45, 0.05], rests_on: board-2, state: painted}
  - {id: tin-1, category: paint tin, position: [-0.05, 0.45, 0.06], contents: paint, color: white}
  - {id: tin-2, category: paint tin, position: [-0.05, 0.45, 0.18], rests_on: tin-1, contents: paint, color: blue}
  - {id: brush-1, category: brush, position: [-0.05, 0.45, 0.25], rests_on: tin-2}
  - {id: sheet-1, category: sandpaper, position: [0.35, 0.45, 0.001], grit: coarse}
  - {id: sheet-2, category: sandpaper, position: [0.35, 0.45, 0.002], rests_on: sheet-1, grit: medium}
  - {id: sheet-3, category: sandpaper, position: [0.35, 0.45, 0.003], rests_on: sheet-2, grit: fine}
  - {id: clamp-1, category: clamp, position: [0.05, 0.10, 0.03]}
