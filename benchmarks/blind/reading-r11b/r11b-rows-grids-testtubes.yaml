name: r11b-rows-grids-testtubes
batch: "reading-r11b"
style: "rows-grids"
description: >
  A test tube rack sits in the middle of the bench. The front row holds six tubes; from left
  to right the liquids are clear, clear, pink, pink, clear, blue, and the fourth tube is
  cracked near the rim. The back row has only three tubes, all empty, each with a rubber
  stopper. Along the right edge there is a line of three beakers running from front to back,
  smallest at the front and biggest at the back.
requests:
  - text: the cracked tube
    targets: [tube-4]
  - text: a tube with pink liquid
    targets: [tube-3, tube-4]
  - text: the blue one
    targets: [tube-6]
  - text: an empty test tube
    targets: [tube-7, tube-8, tube-9]
  - text: the biggest beaker
    targets: [beaker-3]
  - text: the second tube from the left in the front row
    targets: [tube-2]
  - text: a tube with clear liquid
    targets: [tube-1, tube-2, tube-5]
objects:
  - {id: rack-1, category: test tube rack, position: [0.0, 0.35, 0.05]}
  - {id: tube-1, category: test tube, position: [-0.075, 0.33, 0.07], in: rack-1, color: clear}
  - {id: tube-2, category: test tube, position: [-0.045, 0.33, 0.07], in: rack-1, color: clear}
  - {id: tube-3, category: test tube, position: [-0.015, 0.33, 0.07], in: rack-1, color: pink}
  - {id: tube-4, category: test tube, position: [0.015, 0.33, 0.07], in: rack-1, color: pink, state: cracked}
  - {id: tube-5, category: test tube, position: [0.045, 0.33, 0.07], in: rack-1, color: clear}
  - {id: tube-6, category: test tube, position: [0.075, 0.33, 0.07], in: rack-1, color: blue}
  - {id: tube-7, category: test tube, position: [-0.03, 0.37, 0.07], in: rack-1, state: empty, stopper: rubber}
  - {id: tube-8, category: test tube, position: [0.0, 0.37, 0.07], in: rack-1, state: empty, stopper: rubber}
  - {id: tube-9, category: test tube, position: [0.03, 0.37, 0.07], in: rack-1, state: empty, stopper: rubber}
  - {id: beaker-1, category: beaker, position: [0.6, 0.15, 0.03], size: 1}
  - {id: beaker-2, category: beaker, position: [0.6, 0.3, 0.05], size: 2}
  - {id: beaker-3, category: beaker, position: [0.6, 0.48, 0.08], size: 3}
