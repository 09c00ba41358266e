name: "r2-child-nightlight"
batch: "reading-r2"
style: "child"
description: "my night light and bunny are on my bedside table. bunny is pink. bunny is next to the night light. the night light is a moon."
requests:
  - text: "get bunny"
    targets: ["bunny-1"]
  - text: "the moon"
    targets: ["light-1"]
  - text: "my water"
    targets: []
objects:
  - id: "light-1"
    category: "night light"
    position: [0.0, 0.3, 0.06]
    shape: "moon"
  - id: "bunny-1"
    category: "bunny"
    position: [0.13, 0.3, 0.08]
    color: "pink"
