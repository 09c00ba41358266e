name: r12b-terse-list-desk
batch: "reading-r12b"
style: "terse-list"
description: >
  laptop, wireless mouse, two pens (one blue, one black), stapler, a notepad,
  empty coffee mug, phone charger
requests:
  - text: hand me a pen
    targets: [pen-1, pen-2]
  - text: the blue pen please
    targets: [pen-1]
  - text: my mug
    targets: [mug-1]
  - text: can I have the charger
    targets: [charger-1]
  - text: stapler
    targets: [stapler-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.38, 0.01]
  - id: mouse-1
    category: mouse
    position: [0.26, 0.3, 0.02]
    kind: wireless
  - id: pen-1
    category: pen
    position: [-0.24, 0.2, 0.005]
    color: blue
  - id: pen-2
    category: pen
    position: [-0.2, 0.23, 0.005]
    color: black
  - id: stapler-1
    category: stapler
    position: [-0.42, 0.42, 0.03]
  - id: notepad-1
    category: notepad
    position: [-0.32, 0.3, 0.005]
  - id: mug-1
    category: mug
    position: [0.42, 0.46, 0.05]
    kind: coffee
    state: empty
  - id: charger-1
    category: charger
    position: [0.35, 0.62, 0.01]
    kind: phone
