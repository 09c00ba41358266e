name: "r3b-brands-student-desk"
style: "brands"
batch: "reading-r3b"
description: >
  My desk in halls: a can of Red Bull, about half drunk, my iPhone face down
  next to it, the MacBook open in the middle, a tube of Pringles, two Bic
  pens, a black Moleskine notebook and my Brita water bottle at the back.
requests:
  - text: "grab my phone"
    targets: ["phone-1"]
  - text: "the energy drink"
    targets: ["can-1"]
  - text: "a pen"
    targets: ["pen-1", "pen-2"]
  - text: "the Pringles"
    targets: ["tube-1"]
  - text: "my Moleskine"
    targets: ["notebook-1"]
objects:
  - id: "can-1"
    category: "can"
    position: [-0.45, 0.3, 0.06]
    brand: "red bull"
    state: "half drunk"
  - id: "phone-1"
    category: "phone"
    position: [-0.35, 0.25, 0.005]
    brand: "iphone"
    state: "face down"
  - id: "laptop-1"
    category: "laptop"
    position: [0.0, 0.35, 0.01]
    brand: "macbook"
    state: "open"
  - id: "tube-1"
    category: "tube"
    position: [0.3, 0.35, 0.12]
    brand: "pringles"
  - id: "pen-1"
    category: "pen"
    position: [0.25, 0.12, 0.005]
    brand: "bic"
  - id: "pen-2"
    category: "pen"
    position: [0.3, 0.12, 0.005]
    brand: "bic"
  - id: "notebook-1"
    category: "notebook"
    position: [0.45, 0.2, 0.01]
    brand: "moleskine"
    color: "black"
  - id: "bottle-1"
    category: "water bottle"
    position: [0.1, 0.65, 0.12]
    brand: "brita"
