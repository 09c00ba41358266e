name: r8a-terse-list-bedside
batch: "reading-r8a"
style: "terse-list"
description: >
  Lamp. Glasses. Paperback, face down. Phone charger. Glass of water. Alarm clock, two hair ties, lip balm.
requests:
  - text: my glasses please
    targets: [glasses-1]
  - text: I need something to drink
    targets: [glass-1]
  - text: pass me a hair tie
    targets: [hair-tie-1, hair-tie-2]
  - text: the book
    targets: [book-1]
  - text: the charger
    targets: [charger-1]
objects:
  - {id: lamp-1, category: lamp, position: [-0.15, 0.30, 0.20]}
  - {id: glasses-1, category: glasses, position: [0.05, 0.15, 0.02]}
  - {id: book-1, category: book, position: [0.10, 0.25, 0.015], kind: paperback, state: face down}
  - {id: charger-1, category: charger, position: [-0.05, 0.10, 0.01], kind: phone}
  - {id: glass-1, category: glass, position: [0.18, 0.10, 0.06], contents: water}
  - {id: alarm-clock-1, category: alarm clock, position: [0.15, 0.32, 0.05]}
  - {id: hair-tie-1, category: hair tie, position: [-0.02, 0.05, 0.005]}
  - {id: hair-tie-2, category: hair tie, position: [0.00, 0.06, 0.005]}
  - {id: lip-balm-1, category: lip balm, position: [0.22, 0.20, 0.02]}
