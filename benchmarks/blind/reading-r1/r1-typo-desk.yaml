name: r1-typo-desk
batch: reading-r1
style: typos
description: "my laptpo is open on teh desk, there's a blak coffe mug to the rigth of it, three pencils in frnot of the laptop, and a stappler behind the mug."
requests:
  - text: "the coffee mug"
    targets: ["mug-1"]
  - text: "the pencil on the left"
    targets: ["pencil-1"]
  - text: "the stapler"
    targets: ["stapler-1"]
  - text: "something to write with"
    targets: ["pencil-1", "pencil-2", "pencil-3"]
objects:
  - {id: "laptop-1", category: "laptop", position: [0.0, 0.45, 0.1], state: "open"}
  - {id: "mug-1", category: "coffee mug", position: [0.28, 0.45, 0.05], color: "black"}
  - {id: "pencil-1", category: "pencil", position: [-0.05, 0.25, 0.005]}
  - {id: "pencil-2", category: "pencil", position: [0.0, 0.25, 0.005]}
  - {id: "pencil-3", category: "pencil", position: [0.05, 0.25, 0.005]}
  - {id: "stapler-1", category: "stapler", position: [0.28, 0.62, 0.03]}
