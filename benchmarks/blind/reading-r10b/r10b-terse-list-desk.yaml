name: r10b-terse-list-desk
batch: "reading-r10b"
style: "terse-list"
description: >
  Stapler, two pens (black one, blue one), pad of sticky notes, a mug of cold
  coffee, phone charger, scissors, little dish of paperclips.
requests:
  - text: hand me a pen
    targets: [pen-1, pen-2]
  - text: the blue pen please
    targets: [pen-2]
  - text: where's my coffee, pass it over
    targets: [mug-1]
  - text: I need a paperclip
    targets: [dish-1]
  - text: scissors
    targets: [scissors-1]
  - text: give me the charger
    targets: [charger-1]
objects:
  - id: stapler-1
    category: stapler
    position: [-0.35, 0.45, 0.03]
  - id: pen-1
    category: pen
    position: [-0.05, 0.25, 0.005]
    color: black
  - id: pen-2
    category: pen
    position: [0.02, 0.27, 0.005]
    color: blue
  - id: notes-1
    category: sticky notes
    position: [0.2, 0.3, 0.01]
    kind: pad
  - id: mug-1
    category: mug
    position: [0.4, 0.55, 0.05]
    contents: coffee
    state: cold
  - id: charger-1
    category: phone charger
    position: [0.1, 0.7, 0.01]
  - id: scissors-1
    category: scissors
    position: [-0.2, 0.2, 0.005]
  - id: dish-1
    category: dish
    position: [-0.4, 0.7, 0.015]
    size: little
    contents: paperclips
