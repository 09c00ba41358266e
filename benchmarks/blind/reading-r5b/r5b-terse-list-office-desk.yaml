name: r5b-terse-list-office-desk
batch: "reading-r5b"
style: "terse-list"
description: >
  Stapler. Red pen, blue pen, black pen. Notepad, yellow. Coffee cup, half full.
  Laptop. Phone charger. Box of paperclips.
requests:
  - text: hand me a pen
    targets: [pen-1, pen-2, pen-3]
  - text: the blue one, the pen
    targets: [pen-2]
  - text: my coffee
    targets: [cup-1]
  - text: yellow notepad
    targets: [notepad-1]
  - text: got a pencil?
    targets: []
  - text: stapler
    targets: [stapler-1]
objects:
  - {id: stapler-1, category: stapler, position: [-0.40, 0.30, 0.03]}
  - {id: pen-1, category: pen, position: [-0.20, 0.12, 0.01], color: red}
  - {id: pen-2, category: pen, position: [-0.16, 0.12, 0.01], color: blue}
  - {id: pen-3, category: pen, position: [-0.12, 0.12, 0.01], color: black}
  - {id: notepad-1, category: notepad, position: [-0.15, 0.25, 0.01], color: yellow}
  - {id: cup-1, category: cup, position: [0.30, 0.18, 0.05], contents: coffee, state: half full}
  - {id: laptop-1, category: laptop, position: [0.05, 0.35, 0.01]}
  - {id: charger-1, category: charger, position: [0.40, 0.45, 0.01], kind: phone}
  - {id: box-1, category: box, position: [0.42, 0.28, 0.02], contents: paperclips}
