name: lunch-table
description: >
  A napkin lies on a sandwich. Next to it are a red apple and a yellow banana, then a
  strawberry yogurt with a plastic spoon on top of it, and a plastic water bottle on the
  right.
requests:
  - text: give me something to eat
    targets: [sandwich-1, apple-1, banana-1, yogurt-1]
  - text: bring me the yogurt
    targets: [yogurt-1]
objects:
  - {id: sandwich-1, category: sandwich, position: [-0.2, 0.4, 0.02]}
  - {id: napkin-1, category: napkin, position: [-0.2, 0.4, 0.045], rests_on: sandwich-1, color: white}
  - {id: apple-1, category: apple, position: [-0.05, 0.4, 0.04], color: red}
  - {id: banana-1, category: banana, position: [0.08, 0.4, 0.02], color: yellow}
  - {id: yogurt-1, category: yogurt, position: [0.2, 0.4, 0.04], flavor: strawberry}
  - {id: spoon-1, category: spoon, position: [0.2, 0.4, 0.085], rests_on: yogurt-1, material: plastic}
  - {id: bottle-1, category: water bottle, position: [0.32, 0.4, 0.1], material: plastic}
