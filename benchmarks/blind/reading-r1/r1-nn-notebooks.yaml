name: r1-nn-notebooks
batch: reading-r1
style: non-native
description: "On desk there are two notebook, the black one is under of the grey. Near to them, on right side, is a pencil case with three pencil inside of it. Also one calculator is in front of the notebooks."
requests:
  - text: "the black notebook"
    targets: ["nb-black"]
  - text: "a pencil"
    targets: ["pencil-1", "pencil-2", "pencil-3"]
  - text: "the calculator"
    targets: ["calc-1"]
  - text: "a notebook"
    targets: ["nb-black", "nb-grey"]
objects:
  - {id: "nb-black", category: "notebook", position: [0.0, 0.45, 0.01], color: "black"}
  - {id: "nb-grey", category: "notebook", position: [0.0, 0.45, 0.025], rests_on: "nb-black", color: "grey"}
  - {id: "case-1", category: "pencil case", position: [0.26, 0.45, 0.025]}
  - {id: "pencil-1", category: "pencil", position: [0.26, 0.43, 0.02], in: "case-1"}
  - {id: "pencil-2", category: "pencil", position: [0.26, 0.45, 0.02], in: "case-1"}
  - {id: "pencil-3", category: "pencil", position: [0.26, 0.47, 0.02], in: "case-1"}
  - {id: "calc-1", category: "calculator", position: [0.0, 0.24, 0.01]}
