name: r6a-stacks-piles-shed
batch: "reading-r6a"
style: "stacks-piles"
description: >
  On the bench in the shed there are two stacks of paint tins. The left one, from the bottom up:
  white, white, then yellow. The right one is just a big tin of varnish with a little tin of wood
  stain sitting on it. Three sheets of sandpaper are piled in front, coarse at the bottom, then
  medium, then fine on top. A brick is holding down the drawing on the right so it doesn't blow
  away.
requests:
  - text: "the yellow paint"
    targets: [tin-3]
  - text: "a tin of white paint"
    targets: [tin-1, tin-2]
  - text: "the bottom tin on the left"
    targets: [tin-1]
  - text: "the varnish"
    targets: [tin-4]
  - text: "the fine sandpaper"
    targets: [sandpaper-3]
  - text: "that drawing"
    targets: [drawing-1]
  - text: "the wood stain"
    targets: [tin-5]
objects:
  - id: tin-1
    category: tin
    position: [-0.3, 0.55, 0.06]
    contents: paint
    color: white
  - id: tin-2
    category: tin
    position: [-0.3, 0.55, 0.18]
    rests_on: tin-1
    contents: paint
    color: white
  - id: tin-3
    category: tin
    position: [-0.3, 0.55, 0.3]
    rests_on: tin-2
    contents: paint
    color: yellow
  - id: tin-4
    category: tin
    position: [0.05, 0.55, 0.07]
    contents: varnish
    size: 2
  - id: tin-5
    category: tin
    position: [0.05, 0.55, 0.18]
    rests_on: tin-4
    contents: wood stain
    size: 1
  - id: sandpaper-1
    category: sandpaper
    position: [-0.1, 0.2, 0.001]
    grit: coarse
  - id: sandpaper-2
    category: sandpaper
    position: [-0.1, 0.2, 0.002]
    rests_on: sandpaper-1
    grit: medium
  - id: sandpaper-3
    category: sandpaper
    position: [-0.1, 0.2, 0.003]
    rests_on: sandpaper-2
    grit: fine
  - id: drawing-1
    category: drawing
    position: [0.4, 0.35, 0.001]
  - id: brick-1
    category: brick
    position: [0.4, 0.35, 0.035]
    rests_on: drawing-1
