name: r1-terse-lemons-lime
batch: reading-r1
style: terse-list
description: "Kitchen table. Bowl, three lemons in it, a lime to the right of the bowl. Cutting board in front, knife on the board."
requests:
  - text: "a lemon"
    targets: ["lemon-1", "lemon-2", "lemon-3"]
  - text: "hand me the lime"
    targets: ["lime-1"]
  - text: "something to cut with"
    targets: ["knife-1"]
  - text: "an orange please"
    targets: []
objects:
  - {id: "bowl-1", category: "bowl", position: [0.0, 0.45, 0.04]}
  - {id: "lemon-1", category: "lemon", position: [-0.03, 0.45, 0.05], in: "bowl-1"}
  - {id: "lemon-2", category: "lemon", position: [0.03, 0.46, 0.05], in: "bowl-1"}
  - {id: "lemon-3", category: "lemon", position: [0.0, 0.42, 0.07], in: "bowl-1"}
  - {id: "lime-1", category: "lime", position: [0.16, 0.45, 0.025]}
  - {id: "board-1", category: "cutting board", position: [0.0, 0.25, 0.01]}
  - {id: "knife-1", category: "knife", position: [0.02, 0.25, 0.025], rests_on: "board-1"}
