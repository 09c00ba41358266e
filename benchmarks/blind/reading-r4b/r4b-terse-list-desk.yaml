name: r4b-terse-list-desk
batch: "reading-r4b"
style: "terse-list"
description: >
  mug, two blue pens, a red pen, stapler, notebook, calculator, phone charger, roll of tape
requests:
  - text: pass me a blue pen
    targets: [pen-1, pen-2]
  - text: something to write with
    targets: [pen-1, pen-2, pen-3]
  - text: the red pen
    targets: [pen-3]
  - text: the mug please
    targets: [mug-1]
  - text: can you grab the scissors
    targets: []
  - text: tape
    targets: [tape-1]
objects:
  - {id: mug-1, category: mug, position: [-0.35, 0.45, 0.05]}
  - {id: pen-1, category: pen, color: blue, position: [0.05, 0.30, 0.01]}
  - {id: pen-2, category: pen, color: blue, position: [0.09, 0.31, 0.01]}
  - {id: pen-3, category: pen, color: red, position: [0.13, 0.29, 0.01]}
  - {id: stapler-1, category: stapler, position: [0.35, 0.50, 0.03]}
  - {id: notebook-1, category: notebook, position: [-0.05, 0.55, 0.01]}
  - {id: calculator-1, category: calculator, position: [0.25, 0.25, 0.01]}
  - {id: charger-1, category: charger, kind: phone, position: [-0.45, 0.65, 0.02]}
  - {id: tape-1, category: tape, position: [0.45, 0.30, 0.02]}
