name: r1-stack-pancakes
batch: reading-r1
style: stacks-piles
description: "A plate with a stack of four pancakes on it and a strawberry on the very top. To the right of the plate, a jar of maple syrup; to the left, a fork and a knife."
requests:
  - text: "the strawberry"
    targets: ["strawberry-1"]
  - text: "a pancake"
    targets: ["pancake-1", "pancake-2", "pancake-3", "pancake-4"]
  - text: "the syrup"
    targets: ["jar-1"]
  - text: "the fork"
    targets: ["fork-1"]
objects:
  - {id: "plate-1", category: "plate", position: [0.0, 0.4, 0.01]}
  - {id: "pancake-1", category: "pancake", position: [0.0, 0.4, 0.02], rests_on: "plate-1"}
  - {id: "pancake-2", category: "pancake", position: [0.0, 0.4, 0.03], rests_on: "pancake-1"}
  - {id: "pancake-3", category: "pancake", position: [0.0, 0.4, 0.04], rests_on: "pancake-2"}
  - {id: "pancake-4", category: "pancake", position: [0.0, 0.4, 0.05], rests_on: "pancake-3"}
  - {id: "strawberry-1", category: "strawberry", position: [0.0, 0.4, 0.065], rests_on: "pancake-4"}
  - {id: "jar-1", category: "jar", position: [0.22, 0.4, 0.06], contents: "maple syrup"}
  - {id: "fork-1", category: "fork", position: [-0.2, 0.38, 0.005]}
  - {id: "knife-1", category: "knife", position: [-0.25, 0.38, 0.005]}
