name: r14b-rows-grids-test-tubes
batch: "reading-r14b"
style: "rows-grids"
description: >-
  On the school science table there's a rack of test tubes, two rows of four.
  Front row, left to right: blue, blue, clear, green. The back row is all clear
  except the last one on the right, which is cracked and empty. To the right of
  the rack are three petri dishes in a line, and the middle one has mould
  growing in it.
requests:
  - text: a blue tube
    targets: [tube-1, tube-2]
  - text: the green one
    targets: [tube-4]
  - text: the cracked test tube
    targets: [tube-8]
  - text: a clear test tube
    targets: [tube-3, tube-5, tube-6, tube-7]
  - text: the petri dish with the mould
    targets: [dish-2]
  - text: the second tube in the front row
    targets: [tube-2]
  - text: a petri dish
    targets: [dish-1, dish-2, dish-3]
objects:
  - id: rack-1
    category: test tube rack
    position: [-0.20, 0.40, 0.05]
  - id: tube-1
    category: test tube
    position: [-0.29, 0.37, 0.08]
    in: rack-1
    color: blue
  - id: tube-2
    category: test tube
    position: [-0.23, 0.37, 0.08]
    in: rack-1
    color: blue
  - id: tube-3
    category: test tube
    position: [-0.17, 0.37, 0.08]
    in: rack-1
    color: clear
  - id: tube-4
    category: test tube
    position: [-0.11, 0.37, 0.08]
    in: rack-1
    color: green
  - id: tube-5
    category: test tube
    position: [-0.29, 0.43, 0.08]
    in: rack-1
    color: clear
  - id: tube-6
    category: test tube
    position: [-0.23, 0.43, 0.08]
    in: rack-1
    color: clear
  - id: tube-7
    category: test tube
    position: [-0.17, 0.43, 0.08]
    in: rack-1
    color: clear
  - id: tube-8
    category: test tube
    position: [-0.11, 0.43, 0.08]
    in: rack-1
    state: cracked
    contents: empty
  - id: dish-1
    category: petri dish
    position: [0.10, 0.40, 0.01]
  - id: dish-2
    category: petri dish
    position: [0.22, 0.40, 0.01]
    contents: mould
  - id: dish-3
    category: petri dish
    position: [0.34, 0.40, 0.01]
