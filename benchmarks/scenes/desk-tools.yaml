name: desk-tools
description: >
  On a desk lie, from left to right, a blue pen, a black pen, a yellow pencil, a pair of
  red scissors and an orange box cutter. Behind them are a green notebook and a black
  stapler.
requests:
  - text: something I can write with
    targets: [pen-blue, pen-black, pencil-1]
  - text: something to cut with
    targets: [scissors-1, cutter-1]
  - text: hand me a pen
    targets: [pen-blue, pen-black]
  - text: give me the eraser
    targets: []
objects:
  - {id: pen-blue, category: pen, position: [-0.2, 0.35, 0.01], color: blue}
  - {id: pen-black, category: pen, position: [-0.12, 0.35, 0.01], color: black}
  - {id: pencil-1, category: pencil, position: [-0.04, 0.35, 0.01], color: yellow}
  - {id: scissors-1, category: scissors, position: [0.06, 0.35, 0.01], color: red}
  - {id: cutter-1, category: box cutter, position: [0.14, 0.35, 0.01], color: orange}
  - {id: notebook-1, category: notebook, position: [0.0, 0.5, 0.01], color: green}
  - {id: stapler-1, category: stapler, position: [0.22, 0.5, 0.03], color: black}
