name: r14a-terse-list-desk
batch: "reading-r14a"
style: "terse-list"
description: >
  laptop, two blue pens, stapler, yellow notepad, a coffee mug (empty),
  phone charger, little dish of paper clips
requests:
  - text: pass me a pen
    targets: [pen-1, pen-2]
  - text: the notepad please
    targets: [notepad-1]
  - text: I need a paper clip
    targets: [dish-1]
  - text: grab the charger for my phone
    targets: [charger-1]
  - text: something I can pour my coffee into
    targets: [mug-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.40, 0.01]
  - id: pen-1
    category: pen
    position: [0.28, 0.20, 0.005]
    color: blue
  - id: pen-2
    category: pen
    position: [0.31, 0.22, 0.005]
    color: blue
  - id: stapler-1
    category: stapler
    position: [-0.42, 0.35, 0.03]
  - id: notepad-1
    category: notepad
    position: [0.30, 0.35, 0.005]
    color: yellow
  - id: mug-1
    category: mug
    position: [-0.35, 0.18, 0.05]
    kind: coffee
    state: empty
  - id: charger-1
    category: charger
    position: [0.20, 0.62, 0.015]
    kind: phone
  - id: dish-1
    category: dish
    position: [-0.25, 0.55, 0.015]
    size: little
    contents: paper clips
