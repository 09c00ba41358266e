name: r11a-terse-list-desk
batch: "reading-r11a"
style: "terse-list"
description: >
  laptop, black stapler, two pens, pad of sticky notes, coffee mug with a chipped handle, phone charger
requests:
  - text: "hand me a pen"
    targets: [pen-1, pen-2]
  - text: "the stapler"
    targets: [stapler-1]
  - text: "my coffee mug"
    targets: [mug-1]
  - text: "where's the phone charger"
    targets: [charger-1]
  - text: "pass me a pencil"
    targets: []
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.45, 0.01]
  - id: stapler-1
    category: stapler
    position: [0.35, 0.35, 0.03]
    color: black
  - id: pen-1
    category: pen
    position: [0.2, 0.2, 0.005]
  - id: pen-2
    category: pen
    position: [0.25, 0.23, 0.005]
  - id: notes-1
    category: sticky note pad
    position: [0.4, 0.15, 0.01]
  - id: mug-1
    category: mug
    position: [-0.35, 0.3, 0.05]
    kind: coffee
    state: chipped
  - id: charger-1
    category: charger
    position: [-0.2, 0.6, 0.01]
    kind: phone
