name: r8a-operator-notes-lab-bench
batch: "reading-r8a"
style: "operator-notes"
description: >
  Lab bench, viewed from front edge. Back left: test tube rack holding 4 tubes; liquid left to right
  is clear, clear, blue, clear; the blue tube is capped, the rest open. Back right: 500 ml beaker,
  empty. Front centre: digital scale with a plastic weigh boat on the pan; boat holds white powder.
  Front left: two pipettes lying parallel to the edge, nearer one 1 ml, farther one 10 ml. Right of
  the scale: wash bottle, nearly full. Far right, front: box of nitrile gloves.
requests:
  - text: give me the capped tube
    targets: [tube-3]
  - text: a test tube
    targets: [tube-1, tube-2, tube-3, tube-4]
  - text: the 10 ml pipette
    targets: [pipette-2]
  - text: hand me a pipette
    targets: [pipette-1, pipette-2]
  - text: the weigh boat with the powder
    targets: [weigh-boat-1]
  - text: I need the scale
    targets: [scale-1]
  - text: the gloves
    targets: [box-1]
objects:
  - {id: rack-1, category: test tube rack, position: [-0.30, 0.60, 0.05]}
  - {id: tube-1, category: test tube, position: [-0.36, 0.60, 0.07], in: rack-1, color: clear, state: open}
  - {id: tube-2, category: test tube, position: [-0.32, 0.60, 0.07], in: rack-1, color: clear, state: open}
  - {id: tube-3, category: test tube, position: [-0.28, 0.60, 0.07], in: rack-1, color: blue, state: capped}
  - {id: tube-4, category: test tube, position: [-0.24, 0.60, 0.07], in: rack-1, color: clear, state: open}
  - {id: beaker-1, category: beaker, position: [0.30, 0.60, 0.06], capacity: 500 ml, state: empty}
  - {id: scale-1, category: scale, position: [0.00, 0.25, 0.03], kind: digital}
  - {id: weigh-boat-1, category: weigh boat, position: [0.00, 0.25, 0.065], rests_on: scale-1, material: plastic, contents: white powder}
  - {id: pipette-1, category: pipette, position: [-0.30, 0.15, 0.01], capacity: 1 ml}
  - {id: pipette-2, category: pipette, position: [-0.30, 0.22, 0.01], capacity: 10 ml}
  - {id: wash-bottle-1, category: wash bottle, position: [0.18, 0.28, 0.09], state: nearly full}
  - {id: box-1, category: box, position: [0.45, 0.18, 0.05], contents: nitrile gloves}
