name: r1-ops-desk-layout
batch: reading-r1
style: operator-notes
description: "Keyboard centred, its front edge ~15 cm from table edge. Mouse 25 cm right of keyboard centre. Two phones 30 cm left of keyboard centre: black phone nearer, white phone 12 cm directly behind it. Headphones ~20 cm behind keyboard. Bottle of water at far back right corner, approx (+45, +60) cm."
requests:
  - text: "the white phone"
    targets: ["phone-white"]
  - text: "a phone"
    targets: ["phone-black", "phone-white"]
  - text: "something to drink"
    targets: ["bottle-1"]
  - text: "the headphones"
    targets: ["headphones-1"]
objects:
  - {id: "keyboard-1", category: "keyboard", position: [0.0, 0.23, 0.015]}
  - {id: "mouse-1", category: "mouse", position: [0.25, 0.23, 0.02]}
  - {id: "phone-black", category: "phone", position: [-0.3, 0.25, 0.005], color: "black"}
  - {id: "phone-white", category: "phone", position: [-0.3, 0.37, 0.005], color: "white"}
  - {id: "headphones-1", category: "headphones", position: [0.0, 0.45, 0.04]}
  - {id: "bottle-1", category: "bottle", position: [0.45, 0.6, 0.11], contents: "water"}
