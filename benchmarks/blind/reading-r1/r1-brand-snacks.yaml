name: r1-brand-snacks
batch: reading-r1
style: brands
description: "Snack night: a tube of Pringles, a jar of Nutella, a bag of Doritos, and three Kinder bars in a row in front of the jar."
requests:
  - text: "a Kinder bar"
    targets: ["kinder-1", "kinder-2", "kinder-3"]
  - text: "something salty"
    targets: ["tube-1", "bag-1"]
  - text: "the Nutella"
    targets: ["jar-1"]
  - text: "the Doritos"
    targets: ["bag-1"]
objects:
  - {id: "tube-1", category: "tube", position: [-0.25, 0.5, 0.12], brand: "pringles"}
  - {id: "jar-1", category: "jar", position: [0.0, 0.5, 0.07], brand: "nutella"}
  - {id: "bag-1", category: "bag", position: [0.25, 0.5, 0.1], brand: "doritos"}
  - {id: "kinder-1", category: "chocolate bar", position: [-0.06, 0.32, 0.01], brand: "kinder"}
  - {id: "kinder-2", category: "chocolate bar", position: [0.0, 0.32, 0.01], brand: "kinder"}
  - {id: "kinder-3", category: "chocolate bar", position: [0.06, 0.32, 0.01], brand: "kinder"}
