name: r14b-non-native-office
batch: "reading-r14b"
style: "non-native"
description: >-
  My desk in the office: monitor is in middle and keyboard is before it. Left of
  keyboard is the mouse, no sorry, mouse is on right side, on left is notebook
  with black cover. I have two cup of coffee because I forget to bring back the
  first one, the old one is cold and new one is still hot. Behind of monitor is
  small plant in pot. Also the headphones is lying on the notebook.
requests:
  - text: the hot coffee
    targets: [cup-2]
  - text: a cup
    targets: [cup-1, cup-2]
  - text: the notebook
    targets: [notebook-1]
  - text: the mouse
    targets: [mouse-1]
  - text: hand me the stapler
    targets: []
  - text: headphones please
    targets: [headphones-1]
objects:
  - id: monitor-1
    category: monitor
    position: [0.00, 0.55, 0.25]
  - id: keyboard-1
    category: keyboard
    position: [0.00, 0.25, 0.015]
  - id: mouse-1
    category: mouse
    position: [0.30, 0.25, 0.02]
  - id: notebook-1
    category: notebook
    position: [-0.35, 0.25, 0.01]
    cover: black
  - id: headphones-1
    category: headphones
    position: [-0.35, 0.25, 0.05]
    rests_on: notebook-1
  - id: cup-1
    category: cup
    position: [0.40, 0.45, 0.05]
    contents: coffee
    state: cold
  - id: cup-2
    category: cup
    position: [0.30, 0.40, 0.05]
    contents: coffee
    state: hot
  - id: pot-1
    category: pot
    position: [0.05, 0.75, 0.05]
  - id: plant-1
    category: plant
    position: [0.05, 0.75, 0.12]
    in: pot-1
    size: small
