name: r12a-non-native-dining
batch: "reading-r12a"
style: "non-native"
description: >
  Table is prepared for dinner of two person, one place on left and one on
  right. Each place have white plate, and on the plate is lying folded napkin,
  red. Fork is on left from plate and knife on right, so in total two forks
  and two knifes. In middle is standing one tall candle, not burning, and a
  bottle of sparkling water. There is also bread basket with four bread rolls,
  one of them is eaten half.
requests:
  - text: a fork
    targets: [fork-1, fork-2]
  - text: give me the plate on the right
    targets: [plate-2]
  - text: a napkin
    targets: [napkin-1, napkin-2]
  - text: the half-eaten roll
    targets: [roll-4]
  - text: pass the bread, one roll
    targets: [roll-1, roll-2, roll-3, roll-4]
  - text: the candle
    targets: [candle-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.35, 0.2, 0.01]
    color: white
  - id: napkin-1
    category: napkin
    position: [-0.35, 0.2, 0.025]
    rests_on: plate-1
    color: red
    state: folded
  - id: fork-1
    category: fork
    position: [-0.5, 0.2, 0.005]
  - id: knife-1
    category: knife
    position: [-0.2, 0.2, 0.005]
  - id: plate-2
    category: plate
    position: [0.35, 0.2, 0.01]
    color: white
  - id: napkin-2
    category: napkin
    position: [0.35, 0.2, 0.025]
    rests_on: plate-2
    color: red
    state: folded
  - id: fork-2
    category: fork
    position: [0.2, 0.2, 0.005]
  - id: knife-2
    category: knife
    position: [0.5, 0.2, 0.005]
  - id: candle-1
    category: candle
    position: [0.0, 0.45, 0.14]
    state: unlit
  - id: bottle-1
    category: bottle
    position: [0.08, 0.5, 0.15]
    contents: sparkling water
  - id: basket-1
    category: bread basket
    position: [-0.08, 0.55, 0.05]
  - id: roll-1
    category: bread roll
    position: [-0.11, 0.54, 0.07]
    in: basket-1
  - id: roll-2
    category: bread roll
    position: [-0.05, 0.54, 0.07]
    in: basket-1
  - id: roll-3
    category: bread roll
    position: [-0.1, 0.57, 0.07]
    in: basket-1
  - id: roll-4
    category: bread roll
    position: [-0.06, 0.58, 0.07]
    in: basket-1
    state: half eaten
