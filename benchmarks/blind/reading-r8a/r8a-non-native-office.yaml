name: r8a-non-native-office
batch: "reading-r8a"
style: "non-native"
description: >
  On the desk is laptop, grey colour, in the middle. Left from laptop there is two pens, one black
  and one blue, and a notebook what is closed. Behind of the laptop stand the monitor. On right side
  I have my cup of coffee, it is still warm, and the phone is lying on top of a folder. Also a
  stapler, red, near to the edge in front.
requests:
  - text: give me the blue pen
    targets: [pen-2]
  - text: I need a pen
    targets: [pen-1, pen-2]
  - text: can you bring the folder
    targets: [folder-1]
  - text: the stapler
    targets: [stapler-1]
  - text: the closed notebook
    targets: [notebook-1]
  - text: my coffee please
    targets: [cup-1]
objects:
  - {id: laptop-1, category: laptop, position: [0.00, 0.35, 0.01], color: grey}
  - {id: pen-1, category: pen, position: [-0.30, 0.30, 0.005], color: black}
  - {id: pen-2, category: pen, position: [-0.27, 0.30, 0.005], color: blue}
  - {id: notebook-1, category: notebook, position: [-0.38, 0.40, 0.01], state: closed}
  - {id: monitor-1, category: monitor, position: [0.00, 0.70, 0.25]}
  - {id: cup-1, category: cup, position: [0.32, 0.40, 0.05], contents: coffee, state: warm}
  - {id: folder-1, category: folder, position: [0.40, 0.25, 0.01]}
  - {id: phone-1, category: phone, position: [0.40, 0.25, 0.025], rests_on: folder-1}
  - {id: stapler-1, category: stapler, position: [0.10, 0.08, 0.03], color: red}
