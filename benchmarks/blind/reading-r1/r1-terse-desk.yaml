name: r1-terse-desk
batch: reading-r1
style: terse-list
description: "desk: laptop centre, mouse right of it. 3 pens - black, black, blue - lined up left of laptop. stapler. yellow notepad in front of laptop."
requests:
  - text: "a black pen"
    targets: ["pen-1", "pen-2"]
  - text: "something I can write with"
    targets: ["pen-1", "pen-2", "pen-3"]
  - text: "the mouse"
    targets: ["mouse-1"]
  - text: "give me the notepad"
    targets: ["notepad-1"]
objects:
  - {id: "laptop-1", category: "laptop", position: [0.0, 0.45, 0.01]}
  - {id: "mouse-1", category: "mouse", position: [0.25, 0.45, 0.02]}
  - {id: "pen-1", category: "pen", position: [-0.3, 0.45, 0.01], color: "black"}
  - {id: "pen-2", category: "pen", position: [-0.26, 0.45, 0.01], color: "black"}
  - {id: "pen-3", category: "pen", position: [-0.22, 0.45, 0.01], color: "blue"}
  - {id: "stapler-1", category: "stapler", position: [0.3, 0.28, 0.03]}
  - {id: "notepad-1", category: "notepad", position: [0.0, 0.22, 0.005], color: "yellow"}
