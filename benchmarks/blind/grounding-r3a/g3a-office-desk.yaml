name: "g3a-office-desk"
batch: "grounding-r3a"
description: >
  An office desk with an open laptop, a black stapler, a black Sharpie, a blue
  ballpoint pen, a pencil, a yellow pad of Post-it notes, a yellow highlighter,
  a pair of scissors, a tape dispenser and a mug of tea.
requests:
  - text: "quick, I need to jot down a phone number before I forget it"
    kind: "need"
    targets: ["pen-1", "pencil-1", "sharpie-1"]
    why: "anything that writes on paper; the highlighter is not for writing numbers down"
  - text: "hand me the Sharpie"
    kind: "brand"
    targets: ["sharpie-1"]
  - text: "could you pass me the mug I was drinking my tea from"
    kind: "reference"
    targets: ["mug-1"]
  - text: "got anything to cut paper with?"
    kind: "use"
    targets: ["scissors-1"]
  - text: "the blue pen or the pencil, I don't mind which"
    kind: "combined"
    targets: ["pen-1", "pencil-1"]
  - text: "can I borrow a paper clip"
    kind: "category"
    targets: []
    why: "there are no paper clips on the desk"
objects:
  - id: "laptop-1"
    category: "laptop"
    state: "open"
    position: [0.0, 0.45, 0.02]
  - id: "stapler-1"
    category: "stapler"
    color: "black"
    position: [0.45, 0.4, 0.03]
  - id: "sharpie-1"
    category: "marker"
    brand: "sharpie"
    color: "black"
    position: [-0.3, 0.2, 0.01]
  - id: "pen-1"
    category: "pen"
    kind: "ballpoint"
    color: "blue"
    position: [-0.22, 0.15, 0.01]
  - id: "pencil-1"
    category: "pencil"
    position: [-0.15, 0.2, 0.01]
  - id: "postit-1"
    category: "sticky notes"
    brand: "post-it"
    color: "yellow"
    position: [0.3, 0.18, 0.01]
  - id: "highlighter-1"
    category: "highlighter"
    color: "yellow"
    position: [0.35, 0.25, 0.01]
  - id: "scissors-1"
    category: "scissors"
    position: [0.5, 0.15, 0.01]
  - id: "tape-1"
    category: "tape dispenser"
    position: [0.55, 0.55, 0.04]
  - id: "mug-1"
    category: "mug"
    contents: "tea"
    position: [-0.5, 0.4, 0.05]
