name: "r2-brands-bathroom-shelf"
batch: "reading-r2"
style: "brands"
description: "Bathroom shelf, left to right: a tube of Colgate toothpaste, an Oral-B toothbrush, a Gillette razor, a tin of Nivea cream, a bottle of Head & Shoulders shampoo, a bar of Dove soap, and a bottle of Listerine at the end."
requests:
  - text: "the shampoo"
    targets: ["bottle-hs"]
  - text: "the Dove"
    targets: ["soap-1"]
  - text: "something for my teeth"
    targets: ["tube-1", "tb-1", "bottle-lis"]
  - text: "the Gillette"
    targets: ["razor-1"]
objects:
  - id: "tube-1"
    category: "tube"
    position: [-0.3, 0.1, 0.02]
    brand: "colgate"
    contents: "toothpaste"
  - id: "tb-1"
    category: "toothbrush"
    position: [-0.2, 0.1, 0.01]
    brand: "oral-b"
  - id: "razor-1"
    category: "razor"
    position: [-0.1, 0.1, 0.01]
    brand: "gillette"
  - id: "tin-1"
    category: "tin"
    position: [0.0, 0.1, 0.02]
    brand: "nivea"
    contents: "cream"
  - id: "bottle-hs"
    category: "bottle"
    position: [0.1, 0.1, 0.1]
    brand: "head & shoulders"
    contents: "shampoo"
  - id: "soap-1"
    category: "soap"
    position: [0.2, 0.1, 0.015]
    brand: "dove"
  - id: "bottle-lis"
    category: "bottle"
    position: [0.3, 0.1, 0.1]
    brand: "listerine"
