name: r12b-operator-notes-office
batch: "reading-r12b"
style: "operator-notes"
description: >
  Desk A. Monitor centre back. Keyboard directly in front of monitor; mouse to
  its right. Scissors lying on top of the keyboard. Left side, front to back:
  stapler, tape dispenser, desk phone. Right side, back: three ring binders
  standing upright, left to right red, black, red. Coffee cup front right, full.
requests:
  - text: a red binder
    targets: [binder-1, binder-3]
  - text: the black binder
    targets: [binder-2]
  - text: bring me the keyboard
    targets: [keyboard-1]
  - text: the scissors
    targets: [scissors-1]
  - text: the phone
    targets: [phone-1]
objects:
  - id: monitor-1
    category: monitor
    position: [0.0, 0.7, 0.25]
  - id: keyboard-1
    category: keyboard
    position: [0.0, 0.35, 0.015]
  - id: scissors-1
    category: scissors
    position: [0.02, 0.35, 0.035]
    rests_on: keyboard-1
  - id: mouse-1
    category: mouse
    position: [0.28, 0.35, 0.02]
  - id: stapler-1
    category: stapler
    position: [-0.5, 0.15, 0.03]
  - id: dispenser-1
    category: tape dispenser
    position: [-0.5, 0.35, 0.04]
  - id: phone-1
    category: phone
    position: [-0.5, 0.6, 0.04]
    kind: desk
  - id: binder-1
    category: binder
    position: [0.38, 0.7, 0.15]
    color: red
    kind: ring
    state: upright
  - id: binder-2
    category: binder
    position: [0.45, 0.7, 0.15]
    color: black
    kind: ring
    state: upright
  - id: binder-3
    category: binder
    position: [0.52, 0.7, 0.15]
    color: red
    kind: ring
    state: upright
  - id: cup-1
    category: cup
    position: [0.5, 0.12, 0.05]
    contents: coffee
    state: full
