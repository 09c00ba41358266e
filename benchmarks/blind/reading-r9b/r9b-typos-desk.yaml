name: r9b-typos-desk
batch: "reading-r9b"
style: "typos"
description: >
  Im at the desk in the study. Theres a keybaord in the middle and a mouse to the rigth of it,
  the wirless one. Two cofee mugs, the white one is emtpy and the gren one has tea in it
  actualy. Stack of envelpoes on the left with a pair of sissors on top. Headphoens hanging
  off the lamp, no wait, theyre lying next to it. And a rubix cube.
requests:
  - text: the green mug
    targets: [mug-2]
  - text: a mug
    targets: [mug-1, mug-2]
  - text: the scissors
    targets: [scissors-1]
  - text: an envelope
    targets: [env-1, env-2, env-3]
  - text: the mouse
    targets: [mouse-1]
  - text: the Rubik's cube
    targets: [cube-1]
objects:
  - {id: keyboard-1, category: keyboard, position: [0.0, 0.2, 0.015]}
  - {id: mouse-1, category: mouse, kind: wireless, position: [0.3, 0.2, 0.015]}
  - {id: mug-1, category: mug, color: white, state: empty, position: [0.35, 0.45, 0.05]}
  - {id: mug-2, category: mug, color: green, contents: tea, position: [0.45, 0.4, 0.05]}
  - {id: env-1, category: envelope, position: [-0.4, 0.25, 0.002]}
  - {id: env-2, category: envelope, rests_on: env-1, position: [-0.4, 0.25, 0.005]}
  - {id: env-3, category: envelope, rests_on: env-2, position: [-0.4, 0.25, 0.008]}
  - {id: scissors-1, category: scissors, rests_on: env-3, position: [-0.4, 0.25, 0.015]}
  - {id: lamp-1, category: lamp, position: [-0.2, 0.55, 0.2]}
  - {id: headphones-1, category: headphones, position: [-0.05, 0.55, 0.03]}
  - {id: cube-1, category: rubik's cube, position: [0.15, 0.45, 0.03]}
