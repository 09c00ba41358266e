name: r4a-rows-grids-lab-tubes
batch: "reading-r4a"
style: "rows-grids"
description: >
  On the bench is a test tube rack with two rows of four tubes. The front row,
  left to right, is red, red, clear, yellow; the back row is all blue except
  the last one on the right, which is empty. The third tube in the front row
  has a cracked lip. To the right of the rack there are three petri dishes in a
  line, and the middle one is labelled B.
requests:
  - text: "the cracked tube"
    targets: [tube-3]
  - text: "a blue tube"
    targets: [tube-5, tube-6, tube-7]
  - text: "the empty tube"
    targets: [tube-8]
  - text: "a red one from the front row"
    targets: [tube-1, tube-2]
  - text: "dish B"
    targets: [dish-2]
  - text: "a petri dish"
    targets: [dish-1, dish-2, dish-3]
objects:
  - id: rack-1
    category: test tube rack
    position: [-0.1, 0.4, 0.05]
  - id: tube-1
    category: test tube
    position: [-0.22, 0.37, 0.07]
    in: rack-1
    color: red
  - id: tube-2
    category: test tube
    position: [-0.14, 0.37, 0.07]
    in: rack-1
    color: red
  - id: tube-3
    category: test tube
    position: [-0.06, 0.37, 0.07]
    in: rack-1
    color: clear
    state: cracked
  - id: tube-4
    category: test tube
    position: [0.02, 0.37, 0.07]
    in: rack-1
    color: yellow
  - id: tube-5
    category: test tube
    position: [-0.22, 0.43, 0.07]
    in: rack-1
    color: blue
  - id: tube-6
    category: test tube
    position: [-0.14, 0.43, 0.07]
    in: rack-1
    color: blue
  - id: tube-7
    category: test tube
    position: [-0.06, 0.43, 0.07]
    in: rack-1
    color: blue
  - id: tube-8
    category: test tube
    position: [0.02, 0.43, 0.07]
    in: rack-1
    state: empty
  - id: dish-1
    category: petri dish
    position: [0.2, 0.4, 0.008]
  - id: dish-2
    category: petri dish
    position: [0.32, 0.4, 0.008]
    label: b
  - id: dish-3
    category: petri dish
    position: [0.44, 0.4, 0.008]
