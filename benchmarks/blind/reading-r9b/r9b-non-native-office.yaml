name: r9b-non-native-office
batch: "reading-r9b"
style: "non-native"
description: >
  On the office table is laying one laptop grey, and near of it a cup of coffee, still hot.
  Left side there are two notebook, the blue is more big than the red. Also have scissor and
  one calculator, the calculator is at right of the laptop. Behind everything stay a plant in
  small pot.
requests:
  - text: give me the bigger notebook
    targets: [notebook-1]
  - text: a notebook
    targets: [notebook-1, notebook-2]
  - text: the coffee
    targets: [cup-1]
  - text: the calculator
    targets: [calc-1]
  - text: hand me the scissors
    targets: [scissors-1]
objects:
  - {id: laptop-1, category: laptop, color: grey, position: [0.0, 0.25, 0.01]}
  - {id: cup-1, category: cup, contents: coffee, state: hot, position: [-0.12, 0.15, 0.05]}
  - {id: notebook-1, category: notebook, color: blue, size: 2, position: [-0.4, 0.2, 0.01]}
  - {id: notebook-2, category: notebook, color: red, size: 1, position: [-0.4, 0.35, 0.01]}
  - {id: scissors-1, category: scissors, position: [-0.25, 0.05, 0.01]}
  - {id: calc-1, category: calculator, position: [0.3, 0.25, 0.01]}
  - {id: pot-1, category: pot, position: [0.0, 0.6, 0.05]}
  - {id: plant-1, category: plant, in: pot-1, position: [0.0, 0.6, 0.15]}
