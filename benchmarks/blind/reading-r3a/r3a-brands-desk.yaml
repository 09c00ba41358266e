name: "r3a-brands-desk"
style: "brands"
batch: "reading-r3a"
description: >
  Work desk: MacBook in the middle, my iPhone in its blue case to the left of
  it, a Sharpie and a couple of Bic biros in front of the laptop, a Moleskine
  notebook on the right, and a bottle of Evian at the back.
requests:
  - text: "the Sharpie"
    targets: ["marker-1"]
  - text: "something to write with"
    targets: ["marker-1", "pen-1", "pen-2"]
  - text: "the water"
    targets: ["bottle-1"]
  - text: "my phone"
    targets: ["phone-1"]
  - text: "one of the Bics"
    targets: ["pen-1", "pen-2"]
objects:
  - id: "laptop-1"
    category: "laptop"
    position: [0.000, 0.450, 0.010]
    brand: "macbook"
  - id: "phone-1"
    category: "phone"
    position: [-0.300, 0.450, 0.005]
    brand: "iphone"
    color: "blue"
  - id: "marker-1"
    category: "marker"
    position: [-0.080, 0.200, 0.010]
    brand: "sharpie"
  - id: "pen-1"
    category: "pen"
    position: [0.000, 0.200, 0.005]
    brand: "bic"
    kind: "biro"
  - id: "pen-2"
    category: "pen"
    position: [0.050, 0.200, 0.005]
    brand: "bic"
    kind: "biro"
  - id: "notebook-1"
    category: "notebook"
    position: [0.350, 0.450, 0.010]
    brand: "moleskine"
  - id: "bottle-1"
    category: "bottle"
    position: [0.100, 0.750, 0.110]
    brand: "evian"
