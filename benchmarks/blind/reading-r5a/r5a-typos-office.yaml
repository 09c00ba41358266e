name: r5a-typos-office
batch: "reading-r5a"
style: "typos"
description: >
  On the desck theres a black keybaord, the mouse, two notbooks (one red one
  blu), a stappler, a cofee cup thats still half full, a calculater and my
  glases which I keep loosing.
requests:
  - text: the blue notebook
    targets: [notebook-2]
  - text: a notebook
    targets: [notebook-1, notebook-2]
  - text: pass me the stapler
    targets: [stapler-1]
  - text: the calculator
    targets: [calculator-1]
  - text: my glasses
    targets: [glasses-1]
  - text: my coffee
    targets: [cup-1]
objects:
  - {id: keyboard-1, category: keyboard, position: [0.00, 0.30, 0.015], color: black}
  - {id: mouse-1, category: mouse, position: [0.30, 0.30, 0.015]}
  - {id: notebook-1, category: notebook, position: [-0.40, 0.20, 0.01], color: red}
  - {id: notebook-2, category: notebook, position: [-0.40, 0.40, 0.01], color: blue}
  - {id: stapler-1, category: stapler, position: [0.45, 0.55, 0.03]}
  - {id: cup-1, category: cup, position: [0.40, 0.15, 0.05], contents: coffee, fill: half}
  - {id: calculator-1, category: calculator, position: [-0.15, 0.55, 0.01]}
  - {id: glasses-1, category: glasses, position: [0.15, 0.12, 0.02]}
