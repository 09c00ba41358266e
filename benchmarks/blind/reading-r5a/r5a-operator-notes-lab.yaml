name: r5a-operator-notes-lab
batch: "reading-r5a"
style: "operator-notes"
description: >
  Bench, viewed from front edge. Front left: test tube rack holding 3 tubes;
  from left: blue liquid, clear liquid, empty. Centre: 250 ml glass beaker,
  approx. half full of water. Right of beaker, ~10 cm: pipette lying flat, tip
  pointing back. Front right: 2 petri dishes side by side, left one labelled A,
  right one labelled B. Back left: black lab notebook, closed. Back right: box
  of nitrile gloves, size M.
requests:
  - text: bring me the empty test tube
    targets: [tube-3]
  - text: a test tube
    targets: [tube-1, tube-2, tube-3]
  - text: the dish labelled B
    targets: [dish-2]
  - text: the beaker
    targets: [beaker-1]
  - text: gloves please
    targets: [box-1]
  - text: the conical flask
    targets: []
  - text: the tube with the blue stuff
    targets: [tube-1]
objects:
  - {id: rack-1, category: test tube rack, position: [-0.40, 0.15, 0.04]}
  - {id: tube-1, category: test tube, position: [-0.45, 0.15, 0.07], in: rack-1, contents: blue liquid}
  - {id: tube-2, category: test tube, position: [-0.40, 0.15, 0.07], in: rack-1, contents: clear liquid}
  - {id: tube-3, category: test tube, position: [-0.35, 0.15, 0.07], in: rack-1, state: empty}
  - {id: beaker-1, category: beaker, position: [0.00, 0.35, 0.05], material: glass, volume: 250 ml, contents: water, fill: half}
  - {id: pipette-1, category: pipette, position: [0.12, 0.35, 0.005]}
  - {id: dish-1, category: petri dish, position: [0.35, 0.15, 0.007], label: a}
  - {id: dish-2, category: petri dish, position: [0.47, 0.15, 0.007], label: b}
  - {id: notebook-1, category: notebook, position: [-0.40, 0.60, 0.01], color: black, state: closed}
  - {id: box-1, category: box, position: [0.40, 0.60, 0.05], contents: nitrile gloves, glove_size: m}
