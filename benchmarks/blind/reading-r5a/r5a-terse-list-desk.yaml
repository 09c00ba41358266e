name: r5a-terse-list-desk
batch: "reading-r5a"
style: "terse-list"
description: >
  stapler, two black pens, blue notebook, a mug with three pencils in it,
  scissors, pad of sticky notes
requests:
  - text: hand me a pen
    targets: [pen-1, pen-2]
  - text: can I have a pencil
    targets: [pencil-1, pencil-2, pencil-3]
  - text: the notebook please
    targets: [notebook-1]
  - text: the red pen
    targets: []
  - text: something to cut paper with
    targets: [scissors-1]
  - text: the mug
    targets: [mug-1]
objects:
  - {id: stapler-1, category: stapler, position: [-0.40, 0.35, 0.03]}
  - {id: pen-1, category: pen, position: [-0.15, 0.15, 0.005], color: black}
  - {id: pen-2, category: pen, position: [-0.10, 0.16, 0.005], color: black}
  - {id: notebook-1, category: notebook, position: [0.05, 0.30, 0.01], color: blue}
  - {id: mug-1, category: mug, position: [0.35, 0.45, 0.05]}
  - {id: pencil-1, category: pencil, position: [0.34, 0.45, 0.09], in: mug-1}
  - {id: pencil-2, category: pencil, position: [0.35, 0.46, 0.09], in: mug-1}
  - {id: pencil-3, category: pencil, position: [0.36, 0.44, 0.09], in: mug-1}
  - {id: scissors-1, category: scissors, position: [0.30, 0.12, 0.005]}
  - {id: notes-1, category: sticky note pad, position: [-0.30, 0.15, 0.01]}
