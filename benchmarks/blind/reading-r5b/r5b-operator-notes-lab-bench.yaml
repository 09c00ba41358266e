name: r5b-operator-notes-lab-bench
batch: "reading-r5b"
style: "operator-notes"
description: >
  Bench 3, viewed from operator side. Front left: 250 ml beaker, empty. Directly
  behind it: 500 ml beaker containing clear liquid. Centre front: one pipette,
  lying flat, tip pointing right. Centre back: test tube rack holding 4 test
  tubes, all capped; the rightmost tube holds a blue solution, the other three
  look empty. Front right: one box of nitrile gloves. Back right: digital scale,
  powered off, with the lab notebook lying on top of it.
requests:
  - text: the larger beaker
    targets: [beaker-2]
  - text: the empty beaker
    targets: [beaker-1]
  - text: a test tube
    targets: [tube-1, tube-2, tube-3, tube-4]
  - text: the tube with the blue solution
    targets: [tube-4]
  - text: bring the scale over
    targets: [scale-1]
  - text: the notebook
    targets: [notebook-1]
objects:
  - {id: beaker-1, category: beaker, position: [-0.40, 0.10, 0.05], capacity: 250 ml, size: 1, state: empty}
  - {id: beaker-2, category: beaker, position: [-0.40, 0.30, 0.07], capacity: 500 ml, size: 2, contents: clear liquid}
  - {id: pipette-1, category: pipette, position: [0.00, 0.10, 0.01]}
  - {id: rack-1, category: test tube rack, position: [0.00, 0.45, 0.04]}
  - {id: tube-1, category: test tube, position: [-0.06, 0.45, 0.07], in: rack-1, state: capped}
  - {id: tube-2, category: test tube, position: [-0.02, 0.45, 0.07], in: rack-1, state: capped}
  - {id: tube-3, category: test tube, position: [0.02, 0.45, 0.07], in: rack-1, state: capped}
  - {id: tube-4, category: test tube, position: [0.06, 0.45, 0.07], in: rack-1, state: capped, contents: blue solution}
  - {id: box-1, category: box, position: [0.40, 0.10, 0.05], contents: nitrile gloves}
  - {id: scale-1, category: scale, position: [0.40, 0.40, 0.02], kind: digital, state: "off"}
  - {id: notebook-1, category: notebook, position: [0.40, 0.40, 0.05], rests_on: scale-1, kind: lab}
