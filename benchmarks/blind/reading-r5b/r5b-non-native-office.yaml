name: r5b-non-native-office
batch: "reading-r5b"
style: "non-native"
description: >
  On the desk is laptop, it is closed, and near of it two pen, one is blue and
  other is black. There is cup with tea at left side, still hot, be careful. Also
  a notebook with the green cover, and on top of notebook is lying my phone. The
  calculator is in the right, beside of the stapler. Please you do not touch the
  folder with contracts, they are for signing tomorrow.
requests:
  - text: give me the notebook please
    targets: [notebook-1]
  - text: a pen
    targets: [pen-1, pen-2]
  - text: the black pen
    targets: [pen-2]
  - text: my tea
    targets: [cup-1]
  - text: the calculator
    targets: [calculator-1]
  - text: my phone
    targets: [phone-1]
objects:
  - {id: laptop-1, category: laptop, position: [0.00, 0.35, 0.01], state: closed}
  - {id: pen-1, category: pen, position: [0.12, 0.25, 0.01], color: blue}
  - {id: pen-2, category: pen, position: [0.16, 0.25, 0.01], color: black}
  - {id: cup-1, category: cup, position: [-0.40, 0.20, 0.05], contents: tea, state: hot}
  - {id: notebook-1, category: notebook, position: [-0.15, 0.12, 0.01], color: green}
  - {id: phone-1, category: phone, position: [-0.15, 0.12, 0.02], rests_on: notebook-1}
  - {id: calculator-1, category: calculator, position: [0.40, 0.15, 0.01]}
  - {id: stapler-1, category: stapler, position: [0.48, 0.22, 0.03]}
  - {id: folder-1, category: folder, position: [0.30, 0.45, 0.01], contents: contracts}
