name: r12a-non-native-office
batch: "reading-r12a"
style: "non-native"
description: >
  On the table is laying a black notebook and over it two pencils. Left side
  there is the calculator, is old one, some buttons are not working. Also one
  cup of the tea, still warm, and near of the cup a small green plant in pot.
  In right corner at back is printer paper, one pack, not open yet. The scissor
  is in front, it have orange handles.
requests:
  - text: give me a pencil
    targets: [pencil-1, pencil-2]
  - text: the notebook please
    targets: [notebook-1]
  - text: my tea
    targets: [cup-1]
  - text: the scissors with orange handles
    targets: [scissors-1]
  - text: pass me the calculator
    targets: [calculator-1]
  - text: a stapler
    targets: []
objects:
  - id: notebook-1
    category: notebook
    position: [0.0, 0.3, 0.01]
    color: black
  - id: pencil-1
    category: pencil
    position: [-0.02, 0.3, 0.025]
    rests_on: notebook-1
  - id: pencil-2
    category: pencil
    position: [0.02, 0.31, 0.025]
    rests_on: notebook-1
  - id: calculator-1
    category: calculator
    position: [-0.4, 0.3, 0.01]
    state: old
  - id: cup-1
    category: cup
    position: [-0.2, 0.5, 0.05]
    contents: tea
    state: warm
  - id: plant-1
    category: plant
    position: [-0.1, 0.6, 0.1]
    color: green
  - id: pack-1
    category: pack
    position: [0.45, 0.65, 0.03]
    contents: printer paper
    state: unopened
  - id: scissors-1
    category: scissors
    position: [0.1, 0.08, 0.008]
    color: orange
