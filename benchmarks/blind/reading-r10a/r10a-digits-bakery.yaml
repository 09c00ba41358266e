name: r10a-digits-bakery
batch: "reading-r10a"
style: "digits"
description: >
  Prep table, back kitchen. 12 cupcakes on 1 wire cooling rack in the middle, a dozen exactly:
  the front 2 rows (6 cupcakes) have pink icing, the 6 at the back are plain. 2 bags of flour
  on the left, 1 white and 1 wholemeal, the wholemeal behind the white. A couple of lemons in
  front of the flour. A pair of oven mitts on the right with 3 wooden spoons next to them.
  1 carton of eggs, back right.
requests:
  - text: a pink cupcake
    targets: [cupcake-1, cupcake-2, cupcake-3, cupcake-4, cupcake-5, cupcake-6]
  - text: one of the plain cupcakes
    targets: [cupcake-7, cupcake-8, cupcake-9, cupcake-10, cupcake-11, cupcake-12]
  - text: the wholemeal flour
    targets: [bag-2]
  - text: an oven mitt
    targets: [mitt-1, mitt-2]
  - text: a lemon
    targets: [lemon-1, lemon-2]
  - text: the eggs
    targets: [carton-1]
  - text: wooden spoon
    targets: [spoon-1, spoon-2, spoon-3]
objects:
  - id: rack-1
    category: cooling rack
    position: [0.0, 0.42, 0.02]
    material: wire
  - id: cupcake-1
    category: cupcake
    position: [-0.07, 0.3, 0.06]
    rests_on: rack-1
    icing: pink
  - id: cupcake-2
    category: cupcake
    position: [0.0, 0.3, 0.06]
    rests_on: rack-1
    icing: pink
  - id: cupcake-3
    category: cupcake
    position: [0.07, 0.3, 0.06]
    rests_on: rack-1
    icing: pink
  - id: cupcake-4
    category: cupcake
    position: [-0.07, 0.38, 0.06]
    rests_on: rack-1
    icing: pink
  - id: cupcake-5
    category: cupcake
    position: [0.0, 0.38, 0.06]
    rests_on: rack-1
    icing: pink
  - id: cupcake-6
    category: cupcake
    position: [0.07, 0.38, 0.06]
    rests_on: rack-1
    icing: pink
  - id: cupcake-7
    category: cupcake
    position: [-0.07, 0.46, 0.06]
    rests_on: rack-1
    state: plain
  - id: cupcake-8
    category: cupcake
    position: [0.0, 0.46, 0.06]
    rests_on: rack-1
    state: plain
  - id: cupcake-9
    category: cupcake
    position: [0.07, 0.46, 0.06]
    rests_on: rack-1
    state: plain
  - id: cupcake-10
    category: cupcake
    position: [-0.07, 0.54, 0.06]
    rests_on: rack-1
    state: plain
  - id: cupcake-11
    category: cupcake
    position: [0.0, 0.54, 0.06]
    rests_on: rack-1
    state: plain
  - id: cupcake-12
    category: cupcake
    position: [0.07, 0.54, 0.06]
    rests_on: rack-1
    state: plain
  - id: bag-1
    category: bag
    position: [-0.45, 0.42, 0.1]
    contents: flour
    kind: white
  - id: bag-2
    category: bag
    position: [-0.45, 0.58, 0.1]
    contents: flour
    kind: wholemeal
  - id: lemon-1
    category: lemon
    position: [-0.48, 0.22, 0.03]
  - id: lemon-2
    category: lemon
    position: [-0.41, 0.22, 0.03]
  - id: mitt-1
    category: oven mitt
    position: [0.32, 0.25, 0.01]
  - id: mitt-2
    category: oven mitt
    position: [0.42, 0.25, 0.01]
  - id: spoon-1
    category: spoon
    position: [0.3, 0.45, 0.01]
    material: wooden
  - id: spoon-2
    category: spoon
    position: [0.34, 0.45, 0.01]
    material: wooden
  - id: spoon-3
    category: spoon
    position: [0.38, 0.45, 0.01]
    material: wooden
  - id: carton-1
    category: carton
    position: [0.45, 0.7, 0.04]
    contents: eggs
