name: r13a-non-native-office
batch: "reading-r13a"
style: "non-native"
description: >
  On the desk there is computer screen in the back and before it a keyboard,
  black. At right side of keyboard is the mouse, also black. There are two cup,
  one of them have still coffee inside, the other is empty and is blue. Only one
  folder, red, is lying near to the left, and above the folder is one
  calculator. Also there is a plant small in pot, in the corner right back.
requests:
  - text: "the cup with coffee"
    targets: [cup-1]
  - text: "a cup"
    targets: [cup-1, cup-2]
  - text: "the red folder"
    targets: [folder-1]
  - text: "something black"
    targets: [keyboard-1, mouse-1]
  - text: "calculator please"
    targets: [calculator-1]
objects:
  - id: monitor-1
    category: monitor
    position: [0.00, 0.60, 0.22]
  - id: keyboard-1
    category: keyboard
    position: [0.00, 0.30, 0.015]
    color: black
  - id: mouse-1
    category: mouse
    position: [0.28, 0.30, 0.02]
    color: black
  - id: cup-1
    category: cup
    position: [0.40, 0.45, 0.05]
    contents: coffee
  - id: cup-2
    category: cup
    position: [-0.25, 0.50, 0.05]
    color: blue
    state: empty
  - id: folder-1
    category: folder
    position: [-0.40, 0.25, 0.01]
    color: red
  - id: calculator-1
    category: calculator
    position: [-0.40, 0.25, 0.025]
    rests_on: folder-1
  - id: plant-1
    category: plant
    position: [0.50, 0.70, 0.10]
    size: small
