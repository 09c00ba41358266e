name: r6b-typos-kitchen
batch: "reading-r6b"
style: "typos"
description: >
  Theres a blue cofee mug on the left and two spoosn next to it. A plate wiht
  two slices of toast in the middle, one of them has butter on. The tosater is
  at the back (unpluged). Jar of strawbery jam with the lid off, the lid is
  lying besdie it. Salt and peper over on the rigth.
requests:
  - text: a spoon
    targets: [spoon-1, spoon-2]
  - text: the buttered toast
    targets: [toast-1]
  - text: the jam
    targets: [jar-1]
  - text: the lid for the jam
    targets: [lid-1]
  - text: pepper please
    targets: [shaker-2]
  - text: the blue mug
    targets: [mug-1]
objects:
  - id: mug-1
    category: mug
    position: [-0.45, 0.25, 0.05]
    color: blue
    kind: coffee
  - id: spoon-1
    category: spoon
    position: [-0.33, 0.22, 0.005]
  - id: spoon-2
    category: spoon
    position: [-0.30, 0.24, 0.005]
  - id: plate-1
    category: plate
    position: [0.00, 0.25, 0.01]
  - id: toast-1
    category: toast
    position: [-0.04, 0.25, 0.02]
    rests_on: plate-1
    topping: butter
  - id: toast-2
    category: toast
    position: [0.04, 0.25, 0.02]
    rests_on: plate-1
  - id: toaster-1
    category: toaster
    position: [0.00, 0.60, 0.10]
    state: unplugged
  - id: jar-1
    category: jar
    position: [0.20, 0.40, 0.06]
    contents: strawberry jam
    state: open
  - id: lid-1
    category: lid
    position: [0.27, 0.40, 0.005]
  - id: shaker-1
    category: salt shaker
    position: [0.45, 0.30, 0.04]
  - id: shaker-2
    category: pepper shaker
    position: [0.50, 0.32, 0.04]
