name: "r3b-brands-gaming-desk"
style: "brands"
batch: "reading-r3b"
description: >
  Gaming setup: PS5 controller on the left, Xbox controller on the right, a
  can of Monster and a can of Coke Zero in the middle, a Logitech mouse
  over on the right, my AirPods case at the front, and a Razer headset hanging on its
  stand at the back.
requests:
  - text: "the Xbox controller"
    targets: ["ctrl-2"]
  - text: "one of the cans"
    targets: ["can-1", "can-2"]
  - text: "the Coke"
    targets: ["can-2"]
  - text: "my AirPods"
    targets: ["case-1"]
  - text: "the headset stand"
    targets: ["stand-1"]
objects:
  - id: "ctrl-1"
    category: "controller"
    position: [-0.45, 0.25, 0.03]
    brand: "ps5"
  - id: "ctrl-2"
    category: "controller"
    position: [0.45, 0.25, 0.03]
    brand: "xbox"
  - id: "can-1"
    category: "can"
    position: [-0.05, 0.3, 0.07]
    brand: "monster"
  - id: "can-2"
    category: "can"
    position: [0.05, 0.3, 0.06]
    brand: "coke zero"
  - id: "mouse-1"
    category: "mouse"
    position: [0.25, 0.2, 0.02]
    brand: "logitech"
  - id: "case-1"
    category: "case"
    position: [-0.2, 0.15, 0.015]
    brand: "airpods"
  - id: "stand-1"
    category: "stand"
    position: [0.0, 0.65, 0.12]
  - id: "headset-1"
    category: "headset"
    position: [0.0, 0.65, 0.25]
    rests_on: "stand-1"
    brand: "razer"
