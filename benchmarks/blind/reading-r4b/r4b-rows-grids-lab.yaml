name: r4b-rows-grids-lab
batch: "reading-r4b"
style: "rows-grids"
description: >
  Test tube rack in the middle of the bench, two rows of five slots. Front row, from
  the left: blue, blue, clear, empty slot, red. Back row, from the left: empty slot,
  clear, clear, clear, yellow. The tube in the middle slot of the back row is cracked. To the
  right of the rack there's a Petri dish and then a dropper bottle.
requests:
  - text: the red tube
    targets: [tube-4]
  - text: a blue tube
    targets: [tube-1, tube-2]
  - text: the cracked one
    targets: [tube-6]
  - text: the yellow one at the end of the back row
    targets: [tube-8]
  - text: a clear tube that isn't cracked
    targets: [tube-3, tube-5, tube-7]
  - text: the dropper bottle
    targets: [bottle-1]
  - text: the rack
    targets: [rack-1]
objects:
  - {id: rack-1, category: test tube rack, position: [0.0, 0.40, 0.05]}
  - {id: tube-1, category: test tube, color: blue, in: rack-1, position: [-0.08, 0.37, 0.07]}
  - {id: tube-2, category: test tube, color: blue, in: rack-1, position: [-0.04, 0.37, 0.07]}
  - {id: tube-3, category: test tube, color: clear, in: rack-1, position: [0.0, 0.37, 0.07]}
  - {id: tube-4, category: test tube, color: red, in: rack-1, position: [0.08, 0.37, 0.07]}
  - {id: tube-5, category: test tube, color: clear, in: rack-1, position: [-0.04, 0.43, 0.07]}
  - {id: tube-6, category: test tube, color: clear, state: cracked, in: rack-1, position: [0.0, 0.43, 0.07]}
  - {id: tube-7, category: test tube, color: clear, in: rack-1, position: [0.04, 0.43, 0.07]}
  - {id: tube-8, category: test tube, color: yellow, in: rack-1, position: [0.08, 0.43, 0.07]}
  - {id: dish-1, category: petri dish, position: [0.25, 0.40, 0.01]}
  - {id: bottle-1, category: dropper bottle, position: [0.35, 0.40, 0.04]}
