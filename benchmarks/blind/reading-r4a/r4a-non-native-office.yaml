name: r4a-non-native-office
batch: "reading-r4a"
style: "non-native"
description: >
  On the desk there is laptop, it is open, and at the right of laptop is a
  mouse, black colour. Two cups are there, one cup have still tea inside, the
  other one is empty and more big. Behind of laptop stay a plant in small pot.
  Near to the edge I have put my keys and the glasses for reading. Also one
  notebook with red cover, and under it is the envelope from bank.
requests:
  - text: "the bigger cup"
    targets: [cup-2]
  - text: "a cup"
    targets: [cup-1, cup-2]
  - text: "the envelope from the bank"
    targets: [envelope-1]
  - text: "my keys"
    targets: [keys-1]
  - text: "the red notebook"
    targets: [notebook-1]
  - text: "give me my phone"
    targets: []
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.4, 0.1]
    state: open
  - id: mouse-1
    category: mouse
    position: [0.3, 0.35, 0.02]
    color: black
  - id: cup-1
    category: cup
    position: [-0.3, 0.3, 0.05]
    contents: tea
    size: 1
  - id: cup-2
    category: cup
    position: [-0.42, 0.35, 0.06]
    state: empty
    size: 2
  - id: pot-1
    category: pot
    position: [0.0, 0.7, 0.05]
  - id: plant-1
    category: plant
    position: [0.0, 0.7, 0.15]
    in: pot-1
  - id: keys-1
    category: keys
    position: [0.2, 0.08, 0.01]
  - id: glasses-1
    category: reading glasses
    position: [0.32, 0.08, 0.02]
  - id: envelope-1
    category: envelope
    position: [-0.2, 0.15, 0.002]
    from: bank
  - id: notebook-1
    category: notebook
    position: [-0.2, 0.15, 0.015]
    rests_on: envelope-1
    cover: red
