name: r12b-non-native-office
batch: "reading-r12b"
style: "non-native"
description: >
  My desk in the office: laptop computer is open in the middle. On left side are
  standing two mugs, the white is mine, the grey one is of my colleague, please
  not take his. Between them is small plant in pot. Right from laptop I have
  headphones, black, and notebook with red cover. On the notebook is lying my
  glasses. Also some paper clips in little box, and one calculator in the back.
requests:
  - text: my mug
    targets: [mug-1]
  - text: bring a mug
    targets: [mug-1, mug-2]
  - text: the notebook
    targets: [notebook-1]
  - text: the paper clips
    targets: [box-1]
  - text: I need the calculator
    targets: [calculator-1]
  - text: my glasses please
    targets: [glasses-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.35, 0.01]
    state: open
  - id: mug-1
    category: mug
    position: [-0.45, 0.3, 0.05]
    color: white
    owner: me
  - id: mug-2
    category: mug
    position: [-0.3, 0.3, 0.05]
    color: grey
    owner: colleague
  - id: plant-1
    category: plant
    position: [-0.375, 0.32, 0.08]
    size: small
  - id: headphones-1
    category: headphones
    position: [0.3, 0.4, 0.03]
    color: black
  - id: notebook-1
    category: notebook
    position: [0.35, 0.2, 0.01]
    color: red
  - id: glasses-1
    category: glasses
    position: [0.35, 0.2, 0.025]
    rests_on: notebook-1
  - id: box-1
    category: box
    position: [0.2, 0.55, 0.02]
    contents: paper clips
    size: little
  - id: calculator-1
    category: calculator
    position: [0.0, 0.7, 0.01]
