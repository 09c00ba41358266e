name: "r2-terse-desk-mugs"
batch: "reading-r2"
style: "terse-list"
description: "Desk. Laptop in the middle, lid shut. 2 mugs to the right of it, red + blue, red one nearer. 3 pens lined up in front of laptop, l to r: black, black, red. Stapler on the left. Lamp, back left corner."
requests:
  - text: "the red mug"
    targets: ["mug-red"]
  - text: "a black pen"
    targets: ["pen-1", "pen-2"]
  - text: "something to write with"
    targets: ["pen-1", "pen-2", "pen-3"]
  - text: "the mug at the back"
    targets: ["mug-blue"]
objects:
  - id: "laptop-1"
    category: "laptop"
    position: [0.0, 0.42, 0.012]
    state: "closed"
  - id: "mug-red"
    category: "mug"
    position: [0.32, 0.3, 0.05]
    color: "red"
  - id: "mug-blue"
    category: "mug"
    position: [0.32, 0.48, 0.05]
    color: "blue"
  - id: "pen-1"
    category: "pen"
    position: [-0.07, 0.2, 0.006]
    color: "black"
  - id: "pen-2"
    category: "pen"
    position: [0.0, 0.2, 0.006]
    color: "black"
  - id: "pen-3"
    category: "pen"
    position: [0.07, 0.2, 0.006]
    color: "red"
  - id: "stapler-1"
    category: "stapler"
    position: [-0.32, 0.35, 0.025]
  - id: "lamp-1"
    category: "lamp"
    position: [-0.45, 0.75, 0.2]
