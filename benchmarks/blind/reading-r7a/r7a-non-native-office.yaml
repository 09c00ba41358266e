name: r7a-non-native-office
batch: "reading-r7a"
style: "non-native"
description: >
  On the desk is laptop, it is open, and on the left of it there is a mouse of black colour.
  Behind the laptop are standing two monitors, the left one is more big than other.
  Keyboard is in front of the monitors, and I have put my cup with tea near to the keyboard, please be careful, it is very hot.
  Also there are some papers on right side, three documents one over other, and the one at top is the contract which I must sign today.
  A pen is lying over the documents.
requests:
  - text: please give me the bigger monitor
    targets: [monitor-1]
  - text: I need the contract
    targets: [doc-3]
  - text: give me the pen
    targets: [pen-1]
  - text: the mouse
    targets: [mouse-1]
  - text: one of the documents
    targets: [doc-1, doc-2, doc-3]
  - text: my tea
    targets: [cup-1]
objects:
  - id: laptop-1
    category: laptop
    state: open
    position: [0.00, 0.25, 0.01]
  - id: mouse-1
    category: mouse
    color: black
    position: [-0.25, 0.25, 0.02]
  - id: monitor-1
    category: monitor
    size: 2
    position: [-0.25, 0.65, 0.25]
  - id: monitor-2
    category: monitor
    size: 1
    position: [0.25, 0.65, 0.20]
  - id: keyboard-1
    category: keyboard
    position: [0.00, 0.45, 0.01]
  - id: cup-1
    category: cup
    contents: tea
    state: hot
    position: [0.22, 0.42, 0.05]
  - id: doc-1
    category: document
    position: [0.45, 0.30, 0.001]
  - id: doc-2
    category: document
    position: [0.45, 0.30, 0.002]
    rests_on: doc-1
  - id: doc-3
    category: document
    kind: contract
    position: [0.45, 0.30, 0.003]
    rests_on: doc-2
  - id: pen-1
    category: pen
    position: [0.45, 0.30, 0.01]
    rests_on: doc-3
