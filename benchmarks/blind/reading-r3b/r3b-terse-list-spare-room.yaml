name: "r3b-terse-list-spare-room"
style: "terse-list"
batch: "reading-r3b"
description: >
  spare room bedside table: lamp + glass of water. thats it.
requests:
  - text: "bring the water"
    targets: ["glass-1"]
  - text: "the lamp"
    targets: ["lamp-1"]
  - text: "tv remote?"
    targets: []
objects:
  - id: "lamp-1"
    category: "lamp"
    position: [-0.15, 0.4, 0.2]
  - id: "glass-1"
    category: "glass"
    position: [0.15, 0.2, 0.06]
    contents: "water"
