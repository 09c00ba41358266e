name: "r3b-rows-grids-nail-polish"
style: "rows-grids"
batch: "reading-r3b"
description: >
  Manicure station: bottles of nail polish in two rows. Front row of five: the
  first three are pink, the fourth is red and the last one is clear. Back row
  of four: all dark purple except the second, which is gold. A nail file lies
  in front of them.
requests:
  - text: "the gold polish"
    targets: ["polish-7"]
  - text: "a pink one"
    targets: ["polish-1", "polish-2", "polish-3"]
  - text: "the clear polish"
    targets: ["polish-5"]
  - text: "the last one in the back row"
    targets: ["polish-9"]
  - text: "the red nail polish"
    targets: ["polish-4"]
objects:
  - id: "polish-1"
    category: "bottle"
    position: [-0.12, 0.3, 0.03]
    contents: "nail polish"
    color: "pink"
  - id: "polish-2"
    category: "bottle"
    position: [-0.06, 0.3, 0.03]
    contents: "nail polish"
    color: "pink"
  - id: "polish-3"
    category: "bottle"
    position: [0.0, 0.3, 0.03]
    contents: "nail polish"
    color: "pink"
  - id: "polish-4"
    category: "bottle"
    position: [0.06, 0.3, 0.03]
    contents: "nail polish"
    color: "red"
  - id: "polish-5"
    category: "bottle"
    position: [0.12, 0.3, 0.03]
    contents: "nail polish"
    color: "clear"
  - id: "polish-6"
    category: "bottle"
    position: [-0.09, 0.38, 0.03]
    contents: "nail polish"
    color: "dark purple"
  - id: "polish-7"
    category: "bottle"
    position: [-0.03, 0.38, 0.03]
    contents: "nail polish"
    color: "gold"
  - id: "polish-8"
    category: "bottle"
    position: [0.03, 0.38, 0.03]
    contents: "nail polish"
    color: "dark purple"
  - id: "polish-9"
    category: "bottle"
    position: [0.09, 0.38, 0.03]
    contents: "nail polish"
    color: "dark purple"
  - id: "file-1"
    category: "nail file"
    position: [0.0, 0.15, 0.002]
