name: r7b-typos-office
batch: "reading-r7b"
style: "typos"
description: >
  Theres a keybaord and a mosue in teh middle, the mouse is wirelss. Two coffe
  mugs on the rigth, one is emtpy and the othr still has cold cofee in it. A
  notbook with the stappler on top of it, a pencil sharpner, and a bannana
  somone forgot about.
requests:
  - text: the empty mug
    targets: [mug-1]
  - text: a mug
    targets: [mug-1, mug-2]
  - text: the notebook
    targets: [notebook-1]
  - text: whose banana is this, bring it here
    targets: [banana-1]
  - text: the mouse
    targets: [mouse-1]
  - text: the sharpener
    targets: [sharpener-1]
objects:
  - id: keyboard-1
    category: keyboard
    position: [-0.05, 0.35, 0.015]
  - id: mouse-1
    category: mouse
    position: [0.20, 0.35, 0.015]
    kind: wireless
  - id: mug-1
    category: mug
    position: [0.40, 0.40, 0.05]
    state: empty
  - id: mug-2
    category: mug
    position: [0.48, 0.50, 0.05]
    contents: cold coffee
  - id: notebook-1
    category: notebook
    position: [-0.40, 0.35, 0.01]
  - id: stapler-1
    category: stapler
    position: [-0.40, 0.35, 0.04]
    rests_on: notebook-1
  - id: sharpener-1
    category: pencil sharpener
    position: [-0.25, 0.15, 0.015]
  - id: banana-1
    category: banana
    position: [0.05, 0.65, 0.02]
