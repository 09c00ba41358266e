name: r1-brand-bathroom
batch: reading-r1
style: brands
description: "Bathroom shelf: a tube of Colgate, a bottle of Head & Shoulders, a Gillette razor, and a tin of Nivea cream. The razor lies in front of the bottle."
requests:
  - text: "the razor"
    targets: ["razor-1"]
  - text: "the Head & Shoulders"
    targets: ["bottle-1"]
  - text: "the Nivea"
    targets: ["tin-1"]
  - text: "a hairbrush"
    targets: []
objects:
  - {id: "tube-1", category: "tube", position: [-0.25, 0.35, 0.02], brand: "colgate"}
  - {id: "bottle-1", category: "bottle", position: [0.0, 0.45, 0.1], brand: "head & shoulders"}
  - {id: "razor-1", category: "razor", position: [0.0, 0.3, 0.01], brand: "gillette"}
  - {id: "tin-1", category: "tin", position: [0.25, 0.4, 0.02], brand: "nivea", contents: "cream"}
