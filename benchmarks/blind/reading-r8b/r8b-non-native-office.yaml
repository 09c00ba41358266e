name: r8b-non-native-office
batch: "reading-r8b"
style: "non-native"
description: >
  This is desk of my office. Mouse for computer is at right side from
  keyboard, it is wireless one. I have two notebook, the red is for meetings
  and the black is private, please not open it. Pencils are three, all of them
  need sharpen. Small calendar is on the back. Also the cup of tea, it is cold
  now because I forget to drink. Stapler is not here, my colleague take it
  since Tuesday.
requests:
  - text: pass me the stapler
    targets: []
  - text: the notebook for meetings
    targets: [notebook-1]
  - text: a notebook
    targets: [notebook-1, notebook-2]
  - text: a pencil
    targets: [pencil-1, pencil-2, pencil-3]
  - text: the mouse
    targets: [mouse-1]
  - text: my tea
    targets: [cup-1]
objects:
  - id: keyboard-1
    category: keyboard
    position: [0.0, 0.3, 0.015]
  - id: mouse-1
    category: mouse
    kind: wireless
    position: [0.3, 0.3, 0.02]
  - id: notebook-1
    category: notebook
    color: red
    position: [-0.4, 0.25, 0.01]
  - id: notebook-2
    category: notebook
    color: black
    state: private
    position: [-0.4, 0.45, 0.01]
  - id: pencil-1
    category: pencil
    state: needs sharpening
    position: [0.42, 0.45, 0.005]
  - id: pencil-2
    category: pencil
    state: needs sharpening
    position: [0.44, 0.46, 0.005]
  - id: pencil-3
    category: pencil
    state: needs sharpening
    position: [0.46, 0.47, 0.005]
  - id: calendar-1
    category: calendar
    size: small
    position: [0.1, 0.65, 0.06]
  - id: cup-1
    category: cup
    contents: tea
    state: cold
    position: [-0.2, 0.5, 0.05]
