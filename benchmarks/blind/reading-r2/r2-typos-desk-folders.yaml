name: "r2-typos-desk-folders"
batch: "reading-r2"
style: "typos"
description: "My desk: keybaord at the front, monitor behind it, and two speekers, one either side of the moniter. Theres a stack of three folders on the left - the green one is on top of two red ones. Coffe mug on the right, full. A plant in the back corner on the rihgt. And my headphnes are lying in front of the keybaord."
requests:
  - text: "a red folder"
    targets: ["folder-1", "folder-2"]
  - text: "the speaker on the left"
    targets: ["speaker-l"]
  - text: "my headphones"
    targets: ["headphones-1"]
  - text: "the coffee"
    targets: ["mug-1"]
objects:
  - id: "keyboard-1"
    category: "keyboard"
    position: [0.0, 0.3, 0.015]
  - id: "monitor-1"
    category: "monitor"
    position: [0.0, 0.6, 0.2]
  - id: "speaker-l"
    category: "speaker"
    position: [-0.32, 0.6, 0.08]
  - id: "speaker-r"
    category: "speaker"
    position: [0.32, 0.6, 0.08]
  - id: "folder-1"
    category: "folder"
    position: [-0.45, 0.35, 0.005]
    color: "red"
  - id: "folder-2"
    category: "folder"
    position: [-0.45, 0.35, 0.015]
    rests_on: "folder-1"
    color: "red"
  - id: "folder-3"
    category: "folder"
    position: [-0.45, 0.35, 0.025]
    rests_on: "folder-2"
    color: "green"
  - id: "mug-1"
    category: "mug"
    position: [0.42, 0.3, 0.05]
    contents: "coffee"
    state: "full"
  - id: "plant-1"
    category: "plant"
    position: [0.5, 0.78, 0.1]
  - id: "headphones-1"
    category: "headphones"
    position: [0.0, 0.12, 0.03]
