name: r14a-child-tea-party
batch: "reading-r14a"
style: "child"
description: >
  It is a tea party!!! Out in the garden on the little table. There is the
  pink teapot and three cups, two are pink and one is yellow, and the yellow
  one has a daisy in it that I picked myself. Teddy is sitting next to the
  teapot, he only has one eye but he is still nice. Rosie is at the end, she
  is my doll. There is a real cupcake with sprinkles and it is for ME not
  for the toys.
requests:
  - text: a pink cup
    targets: [cup-1, cup-2]
  - text: the daisy
    targets: [daisy-1]
  - text: the cupcake
    targets: [cupcake-1]
  - text: give me Teddy
    targets: [teddy-1]
  - text: a cup please
    targets: [cup-1, cup-2, cup-3]
  - text: Rosie
    targets: [doll-1]
objects:
  - id: teapot-1
    category: teapot
    position: [0.0, 0.30, 0.06]
    color: pink
  - id: cup-1
    category: cup
    position: [-0.15, 0.15, 0.025]
    color: pink
  - id: cup-2
    category: cup
    position: [0.0, 0.12, 0.025]
    color: pink
  - id: cup-3
    category: cup
    position: [0.15, 0.15, 0.025]
    color: yellow
  - id: daisy-1
    category: daisy
    position: [0.15, 0.15, 0.05]
    in: cup-3
  - id: teddy-1
    category: teddy
    position: [-0.18, 0.32, 0.10]
    state: one eye
  - id: doll-1
    category: doll
    position: [0.32, 0.30, 0.10]
    name: rosie
  - id: cupcake-1
    category: cupcake
    position: [-0.30, 0.15, 0.03]
    topping: sprinkles
