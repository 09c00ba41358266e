name: "r3b-brands-bathroom-counter"
style: "brands"
batch: "reading-r3b"
description: >
  Bathroom counter in the guest suite: a tube of Colgate, an Oral-B electric
  toothbrush standing on its charger, a can of Gillette shaving foam, a bottle
  of Head & Shoulders and a blue Nivea tin. No soap though, the Dove ran out
  yesterday.
requests:
  - text: "the toothpaste"
    targets: ["tube-1"]
  - text: "pass me the Nivea"
    targets: ["tin-1"]
  - text: "the shampoo"
    targets: ["bottle-1"]
  - text: "the Dove soap"
    targets: []
  - text: "the toothbrush charger"
    targets: ["charger-1"]
objects:
  - id: "tube-1"
    category: "tube"
    position: [-0.4, 0.3, 0.02]
    brand: "colgate"
  - id: "charger-1"
    category: "charger"
    position: [-0.2, 0.4, 0.015]
  - id: "toothbrush-1"
    category: "toothbrush"
    position: [-0.2, 0.4, 0.12]
    rests_on: "charger-1"
    brand: "oral-b"
    kind: "electric"
  - id: "can-1"
    category: "can"
    position: [0.0, 0.4, 0.09]
    brand: "gillette"
    contents: "shaving foam"
  - id: "bottle-1"
    category: "bottle"
    position: [0.2, 0.4, 0.1]
    brand: "head & shoulders"
  - id: "tin-1"
    category: "tin"
    position: [0.4, 0.3, 0.02]
    brand: "nivea"
    color: "blue"
