name: r11b-operator-notes-labbench
batch: "reading-r11b"
style: "operator-notes"
description: >
  Bench 2, reference = front edge, viewed from operator side. Back left corner: 500 ml glass
  beaker, empty. 20 cm right of it: 250 ml beaker, approx. half full of clear liquid. Centre
  front: digital scale, powered off, one plastic weighing boat sitting on the pan. Front
  right: box of blue nitrile gloves, lid open. Back right: white wash bottle, half full.
  Between scale and glove box: 2 stainless spatulas lying parallel, handles toward operator.
  Front left: lab notebook, closed, black pen lying on top of it. Nothing else on surface.
requests:
  - text: the larger beaker
    targets: [beaker-1]
  - text: the beaker with liquid in it
    targets: [beaker-2]
  - text: hand me a spatula
    targets: [spatula-1, spatula-2]
  - text: the pen
    targets: [pen-1]
  - text: bring the scale over
    targets: [scale-1]
  - text: a beaker
    targets: [beaker-1, beaker-2]
  - text: pass me a pipette
    targets: []
objects:
  - {id: beaker-1, category: beaker, position: [-0.5, 0.55, 0.06], capacity: 500 ml, size: 2, material: glass, state: empty}
  - {id: beaker-2, category: beaker, position: [-0.3, 0.55, 0.045], capacity: 250 ml, size: 1, contents: clear liquid, state: half full}
  - {id: scale-1, category: scale, position: [0.0, 0.15, 0.02], kind: digital, state: "off"}
  - {id: boat-1, category: weighing boat, position: [0.0, 0.15, 0.045], rests_on: scale-1, material: plastic}
  - {id: box-1, category: box, position: [0.45, 0.15, 0.05], contents: blue nitrile gloves, state: open}
  - {id: bottle-1, category: wash bottle, position: [0.5, 0.55, 0.09], color: white, state: half full}
  - {id: spatula-1, category: spatula, position: [0.2, 0.17, 0.005], material: stainless steel}
  - {id: spatula-2, category: spatula, position: [0.24, 0.17, 0.005], material: stainless steel}
  - {id: notebook-1, category: notebook, position: [-0.45, 0.15, 0.01], kind: lab notebook, state: closed}
  - {id: pen-1, category: pen, position: [-0.45, 0.15, 0.025], rests_on: notebook-1, color: black}
