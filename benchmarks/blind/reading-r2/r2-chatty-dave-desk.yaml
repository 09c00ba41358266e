name: "r2-chatty-dave-desk"
batch: "reading-r2"
style: "chatty-prose"
description: "So this is Dave's desk - well, it was Dave's until last Friday, when he moved up to the third floor to be nearer the marketing people. Long story, and I'm not convinced he's thrilled about it. He's left a few things behind. There's a monitor at the back in the middle, a keyboard in front of it, and a mouse just to the right of the keyboard. Over on the left he's stacked three notebooks, a black one at the bottom, then a green one, and a little orange one on top. To the right of the monitor is a potted cactus he named Gerald, which tells you a lot about Dave, and next to the cactus there's a framed photo of his dog. And right at the front on the left there's a coffee cup - empty, thank goodness. I keep meaning to email him about all this but the week has just run away from me."
requests:
  - text: "the black notebook"
    targets: ["nb-1"]
  - text: "bring me Gerald"
    targets: ["cactus-1"]
  - text: "a notebook"
    targets: ["nb-1", "nb-2", "nb-3"]
  - text: "something to drink out of"
    targets: ["cup-1"]
objects:
  - id: "monitor-1"
    category: "monitor"
    position: [0.0, 0.7, 0.2]
  - id: "keyboard-1"
    category: "keyboard"
    position: [0.0, 0.45, 0.015]
  - id: "mouse-1"
    category: "mouse"
    position: [0.26, 0.45, 0.02]
  - id: "nb-1"
    category: "notebook"
    position: [-0.38, 0.42, 0.01]
    color: "black"
  - id: "nb-2"
    category: "notebook"
    position: [-0.38, 0.42, 0.03]
    rests_on: "nb-1"
    color: "green"
  - id: "nb-3"
    category: "notebook"
    position: [-0.38, 0.42, 0.05]
    rests_on: "nb-2"
    color: "orange"
  - id: "cactus-1"
    category: "cactus"
    position: [0.35, 0.7, 0.08]
    name: "gerald"
  - id: "photo-1"
    category: "photo"
    position: [0.5, 0.7, 0.1]
  - id: "cup-1"
    category: "cup"
    position: [-0.42, 0.12, 0.05]
    state: "empty"
