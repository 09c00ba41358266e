name: r10b-non-native-office
batch: "reading-r10b"
style: "non-native"
description: >
  On the desk is laptop, it is closed. Left of laptop there is two notebooks,
  one is red and other one is yellow, the yellow is lying on the red. Is also
  a cup with the tea, still very hot. Behind of the cup stand the lamp. I put
  my keys near of the mouse, and the mouse is black colour. Also there is a
  calculator, old one, it was from my father.
requests:
  - text: can you give me the red notebook
    targets: [notebook-1]
  - text: a notebook
    targets: [notebook-1, notebook-2]
  - text: my keys
    targets: [keys-1]
  - text: pass me the tea
    targets: [cup-1]
  - text: the old calculator
    targets: [calculator-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.4, 0.01]
    state: closed
  - id: notebook-1
    category: notebook
    position: [-0.35, 0.4, 0.005]
    color: red
  - id: notebook-2
    category: notebook
    position: [-0.35, 0.4, 0.015]
    rests_on: notebook-1
    color: yellow
  - id: cup-1
    category: cup
    position: [0.35, 0.25, 0.05]
    contents: tea
    state: hot
  - id: lamp-1
    category: lamp
    position: [0.35, 0.6, 0.2]
  - id: mouse-1
    category: mouse
    position: [0.2, 0.3, 0.015]
    color: black
  - id: keys-1
    category: keys
    position: [0.22, 0.18, 0.01]
  - id: calculator-1
    category: calculator
    position: [-0.2, 0.15, 0.01]
    state: old
    owner: father
