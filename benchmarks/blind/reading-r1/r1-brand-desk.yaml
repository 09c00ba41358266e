name: r1-brand-desk
batch: reading-r1
style: brands
description: "Desk: two Sharpies, a black one and a red one, a Post-it pad, and a Moleskine notebook with a Bic pen lying on it."
requests:
  - text: "the red Sharpie"
    targets: ["sharpie-red"]
  - text: "something to write with"
    targets: ["sharpie-black", "sharpie-red", "pen-1"]
  - text: "the Post-its"
    targets: ["postit-1"]
  - text: "the notebook"
    targets: ["notebook-1"]
objects:
  - {id: "sharpie-black", category: "marker", position: [-0.25, 0.35, 0.01], brand: "sharpie", color: "black"}
  - {id: "sharpie-red", category: "marker", position: [-0.2, 0.35, 0.01], brand: "sharpie", color: "red"}
  - {id: "postit-1", category: "notepad", position: [0.0, 0.3, 0.005], brand: "post-it"}
  - {id: "notebook-1", category: "notebook", position: [0.2, 0.45, 0.01], brand: "moleskine"}
  - {id: "pen-1", category: "pen", position: [0.2, 0.45, 0.025], rests_on: "notebook-1", brand: "bic"}
