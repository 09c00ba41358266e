name: r9a-non-native-office
batch: "reading-r9a"
style: "non-native"
description: >
  On the desk there is laptop and on the left of laptop is standing a lamp black. Two cups is there,
  one with coffee still and one already is empty, the empty is more far from me. I have put my
  keys near to the keyboard, in front. Also there are some papers, it is three, with on them a
  stapler. A plant small in pot is in the corner right at back, I water him every monday.
requests:
  - text: the cup with coffee
    targets: [cup-1]
  - text: a cup
    targets: [cup-1, cup-2]
  - text: my keys
    targets: [keys-1]
  - text: the stapler
    targets: [stapler-1]
  - text: the bottom paper
    targets: [paper-1]
  - text: the plant
    targets: [plant-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.35, 0.01]
  - id: keyboard-1
    category: keyboard
    position: [0.0, 0.20, 0.01]
  - id: lamp-1
    category: lamp
    position: [-0.35, 0.40, 0.20]
    color: black
  - id: cup-1
    category: cup
    position: [0.30, 0.20, 0.05]
    contents: coffee
  - id: cup-2
    category: cup
    position: [0.35, 0.40, 0.05]
    state: empty
  - id: keys-1
    category: keys
    position: [0.05, 0.08, 0.01]
  - id: paper-1
    category: paper
    position: [-0.30, 0.15, 0.001]
  - id: paper-2
    category: paper
    position: [-0.30, 0.15, 0.002]
    rests_on: paper-1
  - id: paper-3
    category: paper
    position: [-0.30, 0.15, 0.003]
    rests_on: paper-2
  - id: stapler-1
    category: stapler
    position: [-0.30, 0.15, 0.03]
    rests_on: paper-3
  - id: plant-1
    category: plant
    state: small
    position: [0.50, 0.60, 0.10]
