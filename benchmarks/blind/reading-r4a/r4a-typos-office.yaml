name: r4a-typos-office
batch: "reading-r4a"
style: "typos"
description: >
  Theres a keybaord in the midle of the desk and a moniter behnd it. To the rigth
  of the keyboard is a mouse pad with the mouse sitting on it. Tow coffe cups on
  the left, one is empy and the other one still has coffe in it, its gone cold.
  A pad of postit notes, a calculater, and a pen holder with three pens in it
  at the back rigth corner.
requests:
  - text: "a pen"
    targets: [pen-1, pen-2, pen-3]
  - text: "the cup with coffee in it"
    targets: [cup-2]
  - text: "the mouse"
    targets: [mouse-1]
  - text: "a cup"
    targets: [cup-1, cup-2]
  - text: "the calculator"
    targets: [calculator-1]
  - text: "the mouse pad"
    targets: [mousepad-1]
objects:
  - id: keyboard-1
    category: keyboard
    position: [0.0, 0.3, 0.015]
  - id: monitor-1
    category: monitor
    position: [0.0, 0.6, 0.2]
  - id: mousepad-1
    category: mouse pad
    position: [0.32, 0.3, 0.002]
  - id: mouse-1
    category: mouse
    position: [0.32, 0.3, 0.02]
    rests_on: mousepad-1
  - id: cup-1
    category: cup
    position: [-0.42, 0.3, 0.05]
    state: empty
  - id: cup-2
    category: cup
    position: [-0.35, 0.45, 0.05]
    contents: coffee
    state: cold
  - id: notes-1
    category: sticky notes
    position: [-0.2, 0.15, 0.01]
  - id: calculator-1
    category: calculator
    position: [0.2, 0.15, 0.01]
  - id: holder-1
    category: pen holder
    position: [0.45, 0.65, 0.05]
  - id: pen-1
    category: pen
    position: [0.44, 0.65, 0.09]
    in: holder-1
  - id: pen-2
    category: pen
    position: [0.46, 0.65, 0.09]
    in: holder-1
  - id: pen-3
    category: pen
    position: [0.45, 0.66, 0.09]
    in: holder-1
