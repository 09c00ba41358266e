name: r14a-non-native-desk
batch: "reading-r14a"
style: "non-native"
description: >
  On the desk there is computer in the middle and the keyboard is before it.
  Mouse is at right side of keyboard, it is black colour. I have two
  notebook, the red one is under of the green one. Also one cup of coffee,
  already cold, it stay near to the lamp in the left corner at back. There
  is also a scissor and one roll of tape, both are in front near to me.
requests:
  - text: give me the red notebook
    targets: [notebook-1]
  - text: a notebook
    targets: [notebook-2, notebook-1]
  - text: my coffee
    targets: [cup-1]
  - text: the scissors
    targets: [scissors-1]
  - text: pass the mouse
    targets: [mouse-1]
objects:
  - id: computer-1
    category: computer
    position: [0.0, 0.55, 0.20]
  - id: keyboard-1
    category: keyboard
    position: [0.0, 0.30, 0.015]
  - id: mouse-1
    category: mouse
    position: [0.28, 0.30, 0.02]
    color: black
  - id: notebook-1
    category: notebook
    position: [0.40, 0.50, 0.01]
    color: red
  - id: notebook-2
    category: notebook
    position: [0.40, 0.50, 0.03]
    rests_on: notebook-1
    color: green
  - id: cup-1
    category: cup
    position: [-0.35, 0.55, 0.05]
    contents: coffee
    state: cold
  - id: lamp-1
    category: lamp
    position: [-0.48, 0.65, 0.20]
  - id: scissors-1
    category: scissors
    position: [-0.15, 0.10, 0.006]
  - id: tape-1
    category: tape
    position: [0.12, 0.10, 0.02]
    kind: roll
