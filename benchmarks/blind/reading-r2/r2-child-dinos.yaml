name: "r2-child-dinos"
batch: "reading-r2"
style: "child"
description: "i have my dinosaurs on my table. theres a big green dinosaur and a little green dinosaur and the little one is next to the big one. the big one is a t rex. RAWR. and theres a blue dinosaur and he is at the back and he has a long long neck. my volcano is in the middle and the dinosaurs are all round it. and theres a orange crayon at the front thats mine too."
requests:
  - text: "the little dinosaur"
    targets: ["dino-small"]
  - text: "a green dinosaur"
    targets: ["dino-big", "dino-small"]
  - text: "the crayon"
    targets: ["crayon-1"]
  - text: "the dinosaur with the long neck"
    targets: ["dino-blue"]
objects:
  - id: "volcano-1"
    category: "volcano"
    position: [0.0, 0.4, 0.08]
  - id: "dino-big"
    category: "dinosaur"
    position: [-0.2, 0.42, 0.06]
    color: "green"
    size: 2
    kind: "t rex"
  - id: "dino-small"
    category: "dinosaur"
    position: [-0.16, 0.28, 0.03]
    color: "green"
    size: 1
  - id: "dino-blue"
    category: "dinosaur"
    position: [0.02, 0.6, 0.07]
    color: "blue"
  - id: "crayon-1"
    category: "crayon"
    position: [0.0, 0.12, 0.005]
    color: "orange"
