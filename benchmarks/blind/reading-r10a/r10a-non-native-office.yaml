name: r10a-non-native-office
batch: "reading-r10a"
style: "non-native"
description: >
  In my desk there is computer monitor in middle and keyboard before it. Left side are two
  folder, the blue is for the invoices, the green one is empty still. On right of keyboard
  stand a cup with pens, I think four pens, and also one scissor is inside. Behind of
  monitor is one pack printer paper. Also my glasses is somewhere on left near to folders,
  I always forget them.
requests:
  - text: the blue folder
    targets: [folder-1]
  - text: give me a folder
    targets: [folder-1, folder-2]
  - text: the scissors
    targets: [scissors-1]
  - text: a pen
    targets: [pen-1, pen-2, pen-3, pen-4]
  - text: my glasses
    targets: [glasses-1]
  - text: can you bring the stapler
    targets: []
objects:
  - id: monitor-1
    category: monitor
    position: [0.0, 0.55, 0.2]
  - id: keyboard-1
    category: keyboard
    position: [0.0, 0.25, 0.015]
  - id: folder-1
    category: folder
    position: [-0.42, 0.35, 0.01]
    color: blue
    contents: invoices
  - id: folder-2
    category: folder
    position: [-0.42, 0.52, 0.01]
    color: green
    state: empty
  - id: cup-1
    category: cup
    position: [0.3, 0.3, 0.05]
  - id: pen-1
    category: pen
    position: [0.29, 0.29, 0.08]
    in: cup-1
  - id: pen-2
    category: pen
    position: [0.31, 0.29, 0.08]
    in: cup-1
  - id: pen-3
    category: pen
    position: [0.29, 0.31, 0.08]
    in: cup-1
  - id: pen-4
    category: pen
    position: [0.31, 0.31, 0.08]
    in: cup-1
  - id: scissors-1
    category: scissors
    position: [0.3, 0.3, 0.09]
    in: cup-1
  - id: pack-1
    category: pack
    position: [0.0, 0.75, 0.03]
    contents: printer paper
  - id: glasses-1
    category: glasses
    position: [-0.25, 0.3, 0.01]
