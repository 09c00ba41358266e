name: r6b-stacks-piles-laundry
batch: "reading-r6b"
style: "stacks-piles"
description: >
  Folding table in the utility room. On the left, a pile of three folded towels:
  white on the bottom, another white, and a grey one on top. Next to that, a
  pile of t-shirts, black at the bottom, then a striped one, then a blue one,
  with a balled-up pair of socks sitting on top. At the back right is a little
  tower of toilet rolls, two side by side with a third balanced across them,
  and a bottle of detergent in front of it.
requests:
  - text: a white towel
    targets: [towel-1, towel-2]
  - text: the grey towel
    targets: [towel-3]
  - text: the striped t-shirt
    targets: [shirt-2]
  - text: the toilet roll on top
    targets: [roll-3]
  - text: a toilet roll
    targets: [roll-1, roll-2, roll-3]
  - text: the socks
    targets: [socks-1]
objects:
  - id: towel-1
    category: towel
    position: [-0.45, 0.35, 0.02]
    color: white
    state: folded
  - id: towel-2
    category: towel
    position: [-0.45, 0.35, 0.06]
    rests_on: towel-1
    color: white
    state: folded
  - id: towel-3
    category: towel
    position: [-0.45, 0.35, 0.10]
    rests_on: towel-2
    color: grey
    state: folded
  - id: shirt-1
    category: t-shirt
    position: [-0.15, 0.35, 0.01]
    color: black
  - id: shirt-2
    category: t-shirt
    position: [-0.15, 0.35, 0.03]
    rests_on: shirt-1
    pattern: striped
  - id: shirt-3
    category: t-shirt
    position: [-0.15, 0.35, 0.05]
    rests_on: shirt-2
    color: blue
  - id: socks-1
    category: socks
    position: [-0.15, 0.35, 0.09]
    rests_on: shirt-3
    state: balled-up
  - id: roll-1
    category: toilet roll
    position: [0.30, 0.55, 0.05]
  - id: roll-2
    category: toilet roll
    position: [0.41, 0.55, 0.05]
  - id: roll-3
    category: toilet roll
    position: [0.355, 0.55, 0.15]
    rests_on: [roll-1, roll-2]
  - id: bottle-1
    category: bottle
    position: [0.35, 0.25, 0.12]
    contents: detergent
