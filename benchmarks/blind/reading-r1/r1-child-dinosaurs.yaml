name: r1-child-dinosaurs
batch: reading-r1
style: child
description: "i have my dinosaurs on the table. the big one is green. the little one is green too. and there is a orange one and he is my favrit. my car is red and it goes really fast. the car is next to the big dinosaur."
requests:
  - text: "the big dinosaur"
    targets: ["dino-big"]
  - text: "a dinosaur"
    targets: ["dino-big", "dino-little", "dino-orange"]
  - text: "the car"
    targets: ["car-1"]
  - text: "the orange dinosaur"
    targets: ["dino-orange"]
objects:
  - {id: "dino-big", category: "dinosaur", position: [-0.08, 0.42, 0.07], color: "green", size: 2}
  - {id: "dino-little", category: "dinosaur", position: [0.12, 0.45, 0.03], color: "green", size: 1}
  - {id: "dino-orange", category: "dinosaur", position: [0.26, 0.35, 0.04], color: "orange"}
  - {id: "car-1", category: "car", position: [-0.26, 0.4, 0.02], color: "red"}
