name: r13b-stacks-piles-workshop
batch: "reading-r13b"
style: "stacks-piles"
description: >
  Over on the left end of the bench is a stack of five wooden offcuts, the longest
  at the bottom and each one shorter going up, like a little ziggurat. In the
  middle, two tins of paint stacked up, white paint on the bottom and black on
  top, and a paintbrush resting across the lid of the black one. On the right
  there's a pile of three sheets of sandpaper: coarse at the bottom, then medium,
  then fine on top.
requests:
  - text: the longest offcut
    targets: [block-1]
  - text: the shortest piece of wood
    targets: [block-5]
  - text: the middle piece of wood in the stack
    targets: [block-3]
  - text: the white paint
    targets: [tin-1]
  - text: the brush
    targets: [brush-1]
  - text: fine sandpaper
    targets: [sp-3]
  - text: a sheet of sandpaper
    targets: [sp-1, sp-2, sp-3]
objects:
  - id: block-1
    category: offcut
    position: [-0.45, 0.35, 0.01]
    material: wood
    size: 5
  - id: block-2
    category: offcut
    position: [-0.45, 0.35, 0.03]
    rests_on: block-1
    material: wood
    size: 4
  - id: block-3
    category: offcut
    position: [-0.45, 0.35, 0.05]
    rests_on: block-2
    material: wood
    size: 3
  - id: block-4
    category: offcut
    position: [-0.45, 0.35, 0.07]
    rests_on: block-3
    material: wood
    size: 2
  - id: block-5
    category: offcut
    position: [-0.45, 0.35, 0.09]
    rests_on: block-4
    material: wood
    size: 1
  - id: tin-1
    category: tin
    position: [0.00, 0.40, 0.06]
    contents: white paint
  - id: tin-2
    category: tin
    position: [0.00, 0.40, 0.18]
    rests_on: tin-1
    contents: black paint
  - id: brush-1
    category: paintbrush
    position: [0.00, 0.40, 0.245]
    rests_on: tin-2
  - id: sp-1
    category: sandpaper
    position: [0.40, 0.30, 0.001]
    grit: coarse
  - id: sp-2
    category: sandpaper
    position: [0.40, 0.30, 0.002]
    rests_on: sp-1
    grit: medium
  - id: sp-3
    category: sandpaper
    position: [0.40, 0.30, 0.003]
    rests_on: sp-2
    grit: fine
