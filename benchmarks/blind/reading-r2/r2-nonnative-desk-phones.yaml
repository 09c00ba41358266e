name: "r2-nonnative-desk-phones"
batch: "reading-r2"
style: "non-native"
description: "On my desk it is a laptop in middle, it is open. At right side of laptop I have put the two phones, the black is mine, the white is from my colleague, the white one is more far from me. Before the laptop, near to me, lies a notebook with the pen on top of it. On left side is a cup with tea, still warm, and a plant in small pot. In back of everything is the printer."
requests:
  - text: "the white phone"
    targets: ["phone-white"]
  - text: "the notebook"
    targets: ["notebook-1"]
  - text: "a phone"
    targets: ["phone-black", "phone-white"]
  - text: "something warm to drink"
    targets: ["cup-1"]
objects:
  - id: "laptop-1"
    category: "laptop"
    position: [0.0, 0.42, 0.012]
    state: "open"
  - id: "phone-black"
    category: "phone"
    position: [0.3, 0.35, 0.005]
    color: "black"
    owner: "user"
  - id: "phone-white"
    category: "phone"
    position: [0.3, 0.5, 0.005]
    color: "white"
    owner: "colleague"
  - id: "notebook-1"
    category: "notebook"
    position: [0.0, 0.18, 0.01]
  - id: "pen-1"
    category: "pen"
    position: [0.0, 0.18, 0.025]
    rests_on: "notebook-1"
  - id: "cup-1"
    category: "cup"
    position: [-0.3, 0.35, 0.05]
    contents: "tea"
    state: "warm"
  - id: "plant-1"
    category: "plant"
    position: [-0.32, 0.55, 0.08]
  - id: "printer-1"
    category: "printer"
    position: [0.0, 0.8, 0.12]
