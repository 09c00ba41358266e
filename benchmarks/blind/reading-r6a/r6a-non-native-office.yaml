name: r6a-non-native-office
batch: "reading-r6a"
style: "non-native"
description: >
  On my desk there is computer and the keyboard in front of it. In left side are two folder, the
  blue one is on the red. Beside of keyboard is mouse, it is wireless one. I have put cup of tea
  near to the lamp but the tea is cold now. Also there is calculator and one stapler which is not
  working since yesterday.
requests:
  - text: "the red folder"
    targets: [folder-1]
  - text: "a folder"
    targets: [folder-1, folder-2]
  - text: "the mouse"
    targets: [mouse-1]
  - text: "my tea"
    targets: [cup-1]
  - text: "the stapler"
    targets: [stapler-1]
  - text: "calculator, please"
    targets: [calculator-1]
objects:
  - id: computer-1
    category: computer
    position: [0.0, 0.6, 0.2]
  - id: keyboard-1
    category: keyboard
    position: [0.0, 0.3, 0.015]
  - id: folder-1
    category: folder
    position: [-0.4, 0.4, 0.005]
    color: red
  - id: folder-2
    category: folder
    position: [-0.4, 0.4, 0.015]
    rests_on: folder-1
    color: blue
  - id: mouse-1
    category: mouse
    position: [0.25, 0.3, 0.02]
    kind: wireless
  - id: lamp-1
    category: lamp
    position: [0.45, 0.65, 0.2]
  - id: cup-1
    category: cup
    position: [0.36, 0.55, 0.05]
    contents: tea
    state: cold
  - id: calculator-1
    category: calculator
    position: [-0.2, 0.2, 0.01]
  - id: stapler-1
    category: stapler
    position: [0.4, 0.2, 0.03]
    state: not working
