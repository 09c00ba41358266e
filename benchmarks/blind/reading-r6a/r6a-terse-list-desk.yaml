name: r6a-terse-list-desk
batch: "reading-r6a"
style: "terse-list"
description: >
  Laptop, stapler, two pens (one blue, one black), mug of cold coffee, pad of sticky notes, scissors.
requests:
  - text: "hand me a pen"
    targets: [pen-1, pen-2]
  - text: "the black pen"
    targets: [pen-2]
  - text: "my coffee"
    targets: [mug-1]
  - text: "something to cut this with"
    targets: [scissors-1]
  - text: "the sticky notes"
    targets: [pad-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.45, 0.01]
  - id: stapler-1
    category: stapler
    position: [-0.35, 0.4, 0.03]
  - id: pen-1
    category: pen
    position: [0.3, 0.2, 0.005]
    color: blue
  - id: pen-2
    category: pen
    position: [0.34, 0.22, 0.005]
    color: black
  - id: mug-1
    category: mug
    position: [0.4, 0.55, 0.05]
    contents: coffee
    state: cold
  - id: pad-1
    category: pad
    position: [-0.3, 0.2, 0.005]
    kind: sticky notes
  - id: scissors-1
    category: scissors
    position: [-0.1, 0.15, 0.005]
