name: r10b-digits-meeting-room
batch: "reading-r10b"
style: "digits"
description: >
  Meeting room table after the 10am: 5 coffee cups left behind, 2 of them
  still full (the 2 nearest the window end on the right), the other 3 empty.
  1 laptop, lid open. 3 whiteboard markers, black, blue and red. A couple of
  notepads and 1 remote for the projector. Somebody also forgot a pair of
  headphones.
requests:
  - text: bring me one of the full cups
    targets: [cup-1, cup-2]
  - text: an empty cup
    targets: [cup-3, cup-4, cup-5]
  - text: the red marker
    targets: [marker-3]
  - text: a notepad
    targets: [notepad-1, notepad-2]
  - text: the projector remote
    targets: [remote-1]
  - text: whose headphones are these, pass them here
    targets: [headphones-1]
objects:
  - id: cup-1
    category: coffee cup
    position: [0.5, 0.4, 0.05]
    state: full
  - id: cup-2
    category: coffee cup
    position: [0.45, 0.6, 0.05]
    state: full
  - id: cup-3
    category: coffee cup
    position: [-0.1, 0.3, 0.05]
    state: empty
  - id: cup-4
    category: coffee cup
    position: [-0.35, 0.65, 0.05]
    state: empty
  - id: cup-5
    category: coffee cup
    position: [0.1, 0.7, 0.05]
    state: empty
  - id: laptop-1
    category: laptop
    position: [0.0, 0.45, 0.1]
    state: open
  - id: marker-1
    category: whiteboard marker
    position: [-0.25, 0.2, 0.01]
    color: black
  - id: marker-2
    category: whiteboard marker
    position: [-0.22, 0.2, 0.01]
    color: blue
  - id: marker-3
    category: whiteboard marker
    position: [-0.19, 0.2, 0.01]
    color: red
  - id: notepad-1
    category: notepad
    position: [0.2, 0.2, 0.005]
  - id: notepad-2
    category: notepad
    position: [-0.45, 0.35, 0.005]
  - id: remote-1
    category: remote
    position: [0.3, 0.3, 0.01]
    kind: projector
  - id: headphones-1
    category: headphones
    position: [-0.4, 0.8, 0.03]
