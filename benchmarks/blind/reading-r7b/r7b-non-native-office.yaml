name: r7b-non-native-office
batch: "reading-r7b"
style: "non-native"
description: >
  On the desk is computer monitor in the middle and keyboard before it. At
  right side there is two cup, one white and one with flowers, the white is
  with tea still. Left side I have put three folder one on other: the blue is
  under, then red, and the green is on top, and on top of all a stapler. Also
  phone is there near the keyboard, black colour.
requests:
  - text: the cup with the tea
    targets: [cup-1]
  - text: a cup
    targets: [cup-1, cup-2]
  - text: I need the red folder
    targets: [folder-2]
  - text: the stapler
    targets: [stapler-1]
  - text: the phone
    targets: [phone-1]
  - text: a folder
    targets: [folder-1, folder-2, folder-3]
objects:
  - id: monitor-1
    category: monitor
    position: [0.0, 0.60, 0.25]
  - id: keyboard-1
    category: keyboard
    position: [0.0, 0.30, 0.015]
  - id: cup-1
    category: cup
    position: [0.40, 0.35, 0.05]
    color: white
    contents: tea
  - id: cup-2
    category: cup
    position: [0.48, 0.45, 0.05]
    pattern: flowers
  - id: folder-1
    category: folder
    position: [-0.40, 0.40, 0.005]
    color: blue
  - id: folder-2
    category: folder
    position: [-0.40, 0.40, 0.015]
    rests_on: folder-1
    color: red
  - id: folder-3
    category: folder
    position: [-0.40, 0.40, 0.025]
    rests_on: folder-2
    color: green
  - id: stapler-1
    category: stapler
    position: [-0.40, 0.40, 0.055]
    rests_on: folder-3
  - id: phone-1
    category: phone
    position: [0.22, 0.25, 0.005]
    color: black
