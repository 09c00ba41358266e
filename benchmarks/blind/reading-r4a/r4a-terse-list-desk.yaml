name: r4a-terse-list-desk
batch: "reading-r4a"
style: "terse-list"
description: >
  laptop, stapler, two pens (one blue, one black), a mug, empty, phone charger,
  yellow sticky notes, ruler
requests:
  - text: "hand me a pen"
    targets: [pen-1, pen-2]
  - text: "the black pen please"
    targets: [pen-2]
  - text: "can I have the mug"
    targets: [mug-1]
  - text: "something to write with"
    targets: [pen-1, pen-2]
  - text: "the yellow thing"
    targets: [sticky-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.45, 0.01]
  - id: stapler-1
    category: stapler
    position: [0.35, 0.3, 0.03]
  - id: pen-1
    category: pen
    position: [-0.3, 0.25, 0.005]
    color: blue
  - id: pen-2
    category: pen
    position: [-0.27, 0.28, 0.005]
    color: black
  - id: mug-1
    category: mug
    position: [0.4, 0.55, 0.05]
    state: empty
  - id: charger-1
    category: phone charger
    position: [-0.4, 0.6, 0.01]
  - id: sticky-1
    category: sticky notes
    position: [0.2, 0.2, 0.01]
    color: yellow
  - id: ruler-1
    category: ruler
    position: [-0.1, 0.15, 0.002]
