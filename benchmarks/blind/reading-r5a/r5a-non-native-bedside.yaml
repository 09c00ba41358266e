name: r5a-non-native-bedside
batch: "reading-r5a"
style: "non-native"
description: >
  Near the bed is small table. On it is lamp, it is off now. A glass with
  water, half full. My phone is there, charging. Book what I read, lying open
  with face down, and my glasses for reading on top of book. Box of tissue,
  and small tube of cream for hands. Also alarm clock, the old one with bells.
requests:
  - text: the glass of water
    targets: [glass-1]
  - text: give me my phone
    targets: [phone-1]
  - text: the tissues
    targets: [box-1]
  - text: my book
    targets: [book-1]
  - text: the TV remote
    targets: []
  - text: hand cream please
    targets: [tube-1]
objects:
  - {id: lamp-1, category: lamp, position: [-0.15, 0.35, 0.15], state: "off"}
  - {id: glass-1, category: glass, position: [0.10, 0.15, 0.05], contents: water, fill: half}
  - {id: phone-1, category: phone, position: [0.15, 0.30, 0.005], state: charging}
  - {id: book-1, category: book, position: [-0.10, 0.12, 0.015], state: open face down}
  - {id: glasses-1, category: glasses, position: [-0.10, 0.12, 0.035], rests_on: book-1, kind: reading}
  - {id: box-1, category: box, position: [0.05, 0.38, 0.05], contents: tissues}
  - {id: tube-1, category: tube, position: [0.18, 0.10, 0.01], contents: hand cream}
  - {id: clock-1, category: alarm clock, position: [0.20, 0.45, 0.05], age: old, kind: bells}
