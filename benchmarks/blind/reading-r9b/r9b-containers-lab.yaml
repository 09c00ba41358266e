name: r9b-containers-lab
batch: "reading-r9b"
style: "containers"
description: >
  Bench 3: a cardboard box with two boxes of gloves in it (one medium, one large). A plastic tub
  with 3 test tubes. A flask of distilled water with a stopper. Petri dish, lid on.
requests:
  - text: the large gloves
    targets: [gloves-2]
  - text: a box of gloves
    targets: [gloves-1, gloves-2]
  - text: a test tube
    targets: [tube-1, tube-2, tube-3]
  - text: the distilled water
    targets: [flask-1]
  - text: the petri dish
    targets: [dish-1]
objects:
  - {id: box-1, category: box, material: cardboard, position: [-0.3, 0.4, 0.1]}
  - {id: gloves-1, category: box, contents: gloves, glove_size: medium, in: box-1, position: [-0.34, 0.4, 0.08]}
  - {id: gloves-2, category: box, contents: gloves, glove_size: large, in: box-1, position: [-0.26, 0.4, 0.08]}
  - {id: tub-1, category: tub, material: plastic, position: [0.0, 0.35, 0.05]}
  - {id: tube-1, category: test tube, in: tub-1, position: [-0.02, 0.35, 0.06]}
  - {id: tube-2, category: test tube, in: tub-1, position: [0.0, 0.35, 0.06]}
  - {id: tube-3, category: test tube, in: tub-1, position: [0.02, 0.35, 0.06]}
  - {id: flask-1, category: flask, contents: distilled water, position: [0.25, 0.4, 0.1]}
  - {id: stopper-1, category: stopper, rests_on: flask-1, position: [0.25, 0.4, 0.21]}
  - {id: dish-1, category: petri dish, position: [0.2, 0.1, 0.01]}
  - {id: dlid-1, category: lid, rests_on: dish-1, position: [0.2, 0.1, 0.02]}
