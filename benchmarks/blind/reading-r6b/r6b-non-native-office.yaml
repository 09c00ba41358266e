name: r6b-non-native-office
batch: "reading-r6b"
style: "non-native"
description: >
  On the desk there is laptop, it is open and stay in the middle. Left from
  laptop are two notebooks, the black one is more big than the grey one, and
  the grey is more near to me. Right of laptop is a mouse, wireless. On right
  side stand a cup of tea, still hot, and behind the cup is small cactus in pot.
  Also there are three pen: two blue, one green, they lie together in front of
  laptop. My phone is at back left, under two papers, I put them on it.
requests:
  - text: the big notebook
    targets: [notebook-1]
  - text: a blue pen
    targets: [pen-1, pen-2]
  - text: a pen
    targets: [pen-1, pen-2, pen-3]
  - text: my phone
    targets: [phone-1]
  - text: the tea
    targets: [cup-1]
  - text: the mouse
    targets: [mouse-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.00, 0.40, 0.01]
    state: open
  - id: notebook-1
    category: notebook
    position: [-0.38, 0.42, 0.01]
    color: black
    size: 2
  - id: notebook-2
    category: notebook
    position: [-0.38, 0.20, 0.01]
    color: grey
    size: 1
  - id: mouse-1
    category: mouse
    position: [0.25, 0.35, 0.02]
    kind: wireless
  - id: cup-1
    category: cup
    position: [0.45, 0.22, 0.05]
    contents: tea
    state: hot
  - id: cactus-1
    category: cactus
    position: [0.45, 0.45, 0.07]
    size: small
  - id: pen-1
    category: pen
    position: [-0.05, 0.14, 0.005]
    color: blue
  - id: pen-2
    category: pen
    position: [0.00, 0.15, 0.005]
    color: blue
  - id: pen-3
    category: pen
    position: [0.05, 0.14, 0.005]
    color: green
  - id: phone-1
    category: phone
    position: [-0.20, 0.62, 0.005]
  - id: paper-1
    category: paper
    position: [-0.20, 0.62, 0.011]
    rests_on: phone-1
  - id: paper-2
    category: paper
    position: [-0.20, 0.62, 0.012]
    rests_on: paper-1
