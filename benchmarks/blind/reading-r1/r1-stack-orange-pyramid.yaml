name: r1-stack-orange-pyramid
batch: reading-r1
style: stacks-piles
description: "Fourteen oranges are stacked in a pyramid near the back of the kitchen table: nine on the bottom in a three-by-three square, four on those, and one on top. A lemon sits to the left of the pyramid, and a knife lies in front of the pyramid."
requests:
  - text: "the top orange"
    targets: ["orange-c00"]
  - text: "an orange"
    targets: ["orange-a00", "orange-a01", "orange-a02", "orange-a10", "orange-a11", "orange-a12", "orange-a20", "orange-a21", "orange-a22", "orange-b00", "orange-b01", "orange-b10", "orange-b11", "orange-c00"]
  - text: "the lemon"
    targets: ["lemon-1"]
  - text: "the knife"
    targets: ["knife-1"]
objects:
  - {id: "orange-a00", category: "orange", position: [-0.08, 0.5, 0.04]}
  - {id: "orange-a01", category: "orange", position: [0.0, 0.5, 0.04]}
  - {id: "orange-a02", category: "orange", position: [0.08, 0.5, 0.04]}
  - {id: "orange-a10", category: "orange", position: [-0.08, 0.58, 0.04]}
  - {id: "orange-a11", category: "orange", position: [0.0, 0.58, 0.04]}
  - {id: "orange-a12", category: "orange", position: [0.08, 0.58, 0.04]}
  - {id: "orange-a20", category: "orange", position: [-0.08, 0.66, 0.04]}
  - {id: "orange-a21", category: "orange", position: [0.0, 0.66, 0.04]}
  - {id: "orange-a22", category: "orange", position: [0.08, 0.66, 0.04]}
  - {id: "orange-b00", category: "orange", position: [-0.04, 0.54, 0.097], rests_on: ["orange-a00", "orange-a01", "orange-a10", "orange-a11"]}
  - {id: "orange-b01", category: "orange", position: [0.04, 0.54, 0.097], rests_on: ["orange-a01", "orange-a02", "orange-a11", "orange-a12"]}
  - {id: "orange-b10", category: "orange", position: [-0.04, 0.62, 0.097], rests_on: ["orange-a10", "orange-a11", "orange-a20", "orange-a21"]}
  - {id: "orange-b11", category: "orange", position: [0.04, 0.62, 0.097], rests_on: ["orange-a11", "orange-a12", "orange-a21", "orange-a22"]}
  - {id: "orange-c00", category: "orange", position: [0.0, 0.58, 0.153], rests_on: ["orange-b00", "orange-b01", "orange-b10", "orange-b11"]}
  - {id: "lemon-1", category: "lemon", position: [-0.25, 0.58, 0.03]}
  - {id: "knife-1", category: "knife", position: [0.0, 0.35, 0.01]}
