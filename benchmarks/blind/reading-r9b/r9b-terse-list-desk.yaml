name: r9b-terse-list-desk
batch: "reading-r9b"
style: "terse-list"
description: >
  Office desk. mug, two pens, stapler, sticky notes, laptop, glasses case, black phone charger.
requests:
  - text: hand me a pen
    targets: [pen-1, pen-2]
  - text: the stapler please
    targets: [stapler-1]
  - text: pass me the charger
    targets: [charger-1]
  - text: where's my glasses case
    targets: [case-1]
objects:
  - {id: mug-1, category: mug, position: [-0.35, 0.25, 0.05]}
  - {id: pen-1, category: pen, position: [-0.15, 0.15, 0.01]}
  - {id: pen-2, category: pen, position: [-0.12, 0.18, 0.01]}
  - {id: stapler-1, category: stapler, position: [0.3, 0.2, 0.03]}
  - {id: notes-1, category: sticky notes, position: [0.15, 0.1, 0.01]}
  - {id: laptop-1, category: laptop, position: [0.0, 0.4, 0.01]}
  - {id: case-1, category: glasses case, position: [0.35, 0.4, 0.02]}
  - {id: charger-1, category: charger, color: black, position: [0.2, 0.45, 0.01], kind: phone charger}
