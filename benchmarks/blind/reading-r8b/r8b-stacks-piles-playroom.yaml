name: r8b-stacks-piles-playroom
batch: "reading-r8b"
style: "stacks-piles"
description: >
  On the little table in the playroom Theo has built three towers out of
  wooden blocks. The tallest one, on the left, goes red, yellow, red, green
  from the bottom up, and there's a tiny plastic knight standing on the very
  top. The middle tower is just two blue blocks. The right-hand one is a big
  square block with a triangle block on top like a roof, both painted white.
  At the back there's a pile of three picture books, and a toy car is parked
  on the top one.
requests:
  - text: a red block
    targets: [block-1, block-3]
  - text: the knight
    targets: [knight-1]
  - text: the triangle
    targets: [block-8]
  - text: the green block
    targets: [block-4]
  - text: a blue block
    targets: [block-5, block-6]
  - text: the bottom picture book
    targets: [book-1]
  - text: the toy car
    targets: [car-1]
objects:
  - id: block-1
    category: block
    material: wooden
    color: red
    position: [-0.3, 0.3, 0.025]
  - id: block-2
    category: block
    material: wooden
    color: yellow
    rests_on: block-1
    position: [-0.3, 0.3, 0.075]
  - id: block-3
    category: block
    material: wooden
    color: red
    rests_on: block-2
    position: [-0.3, 0.3, 0.125]
  - id: block-4
    category: block
    material: wooden
    color: green
    rests_on: block-3
    position: [-0.3, 0.3, 0.175]
  - id: knight-1
    category: knight
    material: plastic
    size: tiny
    rests_on: block-4
    position: [-0.3, 0.3, 0.22]
  - id: block-5
    category: block
    material: wooden
    color: blue
    position: [0.0, 0.3, 0.025]
  - id: block-6
    category: block
    material: wooden
    color: blue
    rests_on: block-5
    position: [0.0, 0.3, 0.075]
  - id: block-7
    category: block
    material: wooden
    shape: square
    size: big
    color: white
    position: [0.3, 0.3, 0.04]
  - id: block-8
    category: block
    material: wooden
    shape: triangle
    color: white
    rests_on: block-7
    position: [0.3, 0.3, 0.105]
  - id: book-1
    category: picture book
    position: [0.0, 0.65, 0.005]
  - id: book-2
    category: picture book
    rests_on: book-1
    position: [0.0, 0.65, 0.015]
  - id: book-3
    category: picture book
    rests_on: book-2
    position: [0.0, 0.65, 0.025]
  - id: car-1
    category: toy car
    rests_on: book-3
    position: [0.0, 0.65, 0.045]
