name: r5b-rows-grids-paint-tins
batch: "reading-r5b"
style: "rows-grids"
description: >
  Paint tins in two rows on the workshop bench. Back row, left to right: blue,
  blue, green. Front row, left to right: yellow, white, white, and a black one on
  the end. The second tin in the front row is open with a brush resting across
  it. The green one is dented.
requests:
  - text: the open tin
    targets: [tin-5]
  - text: a tin of blue paint
    targets: [tin-1, tin-2]
  - text: a white tin
    targets: [tin-5, tin-6]
  - text: the brush
    targets: [brush-1]
  - text: the last tin in the front row
    targets: [tin-7]
  - text: the first one in the back row
    targets: [tin-1]
  - text: the dented tin
    targets: [tin-3]
objects:
  - {id: tin-1, category: tin, position: [-0.20, 0.40, 0.06], contents: paint, color: blue}
  - {id: tin-2, category: tin, position: [-0.05, 0.40, 0.06], contents: paint, color: blue}
  - {id: tin-3, category: tin, position: [0.10, 0.40, 0.06], contents: paint, color: green, state: dented}
  - {id: tin-4, category: tin, position: [-0.30, 0.20, 0.06], contents: paint, color: yellow}
  - {id: tin-5, category: tin, position: [-0.15, 0.20, 0.06], contents: paint, color: white, state: open}
  - {id: tin-6, category: tin, position: [0.00, 0.20, 0.06], contents: paint, color: white}
  - {id: tin-7, category: tin, position: [0.15, 0.20, 0.06], contents: paint, color: black}
  - {id: brush-1, category: brush, position: [-0.15, 0.20, 0.13], rests_on: tin-5}
