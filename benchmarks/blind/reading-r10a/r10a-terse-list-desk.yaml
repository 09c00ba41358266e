name: r10a-terse-list-desk
batch: "reading-r10a"
style: "terse-list"
description: >
  laptop, black mouse, two pens, stapler, pad of sticky notes, empty coffee mug, phone charger
requests:
  - text: hand me a pen
    targets: [pen-1, pen-2]
  - text: the mouse please
    targets: [mouse-1]
  - text: can I have that mug
    targets: [mug-1]
  - text: where's the charger, pass it over
    targets: [charger-1]
  - text: stapler
    targets: [stapler-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.42, 0.01]
  - id: mouse-1
    category: mouse
    position: [0.32, 0.3, 0.02]
    color: black
  - id: pen-1
    category: pen
    position: [-0.3, 0.2, 0.005]
  - id: pen-2
    category: pen
    position: [-0.26, 0.23, 0.005]
  - id: stapler-1
    category: stapler
    position: [-0.42, 0.5, 0.03]
  - id: notes-1
    category: sticky note pad
    position: [-0.2, 0.36, 0.01]
  - id: mug-1
    category: mug
    position: [0.42, 0.56, 0.05]
    state: empty
    kind: coffee
  - id: charger-1
    category: charger
    position: [0.2, 0.66, 0.01]
    kind: phone
