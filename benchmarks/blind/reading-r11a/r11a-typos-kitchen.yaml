name: r11a-typos-kitchen
batch: "reading-r11a"
style: "typos"
description: >
  Theres a bowl of strawberies on the counter, and next to it teh blender with the lid
  of. Two glases, one has orange juce in it and the othr one is empty. A loaf of bred is
  on the choping bord, and the butter knife is leanig agaisnt the toaster. Oh and the
  kettel at the back, its still warm.
requests:
  - text: "the strawberries"
    targets: [bowl-1]
  - text: "the glass with juice"
    targets: [glass-1]
  - text: "an empty glass"
    targets: [glass-2]
  - text: "a glass"
    targets: [glass-1, glass-2]
  - text: "the bread"
    targets: [bread-1]
  - text: "the chopping board"
    targets: [board-1]
  - text: "the butter knife"
    targets: [knife-1]
objects:
  - id: bowl-1
    category: bowl
    position: [-0.4, 0.35, 0.04]
    contents: strawberries
  - id: blender-1
    category: blender
    position: [-0.2, 0.5, 0.15]
    state: lid off
  - id: glass-1
    category: glass
    position: [0.0, 0.25, 0.06]
    contents: orange juice
  - id: glass-2
    category: glass
    position: [0.08, 0.27, 0.06]
    state: empty
  - id: board-1
    category: chopping board
    position: [0.25, 0.3, 0.01]
  - id: bread-1
    category: bread
    position: [0.25, 0.3, 0.07]
    rests_on: board-1
    kind: loaf
  - id: toaster-1
    category: toaster
    position: [0.45, 0.5, 0.09]
  - id: knife-1
    category: knife
    position: [0.4, 0.42, 0.01]
    kind: butter
  - id: kettle-1
    category: kettle
    position: [0.0, 0.7, 0.11]
    state: warm
