name: r1-nn-plates-fork
batch: reading-r1
style: non-native
description: "On the table is three plate, one on other, and on the plate of top is lying a fork. Left from the plates stand a glass with the water, and one bread is in basket behind of the glass."
requests:
  - text: "the bottom plate"
    targets: ["plate-1"]
  - text: "the fork"
    targets: ["fork-1"]
  - text: "something to drink"
    targets: ["glass-1"]
  - text: "bring me the bread"
    targets: ["bread-1"]
objects:
  - {id: "plate-1", category: "plate", position: [0.0, 0.4, 0.01]}
  - {id: "plate-2", category: "plate", position: [0.0, 0.4, 0.025], rests_on: "plate-1"}
  - {id: "plate-3", category: "plate", position: [0.0, 0.4, 0.04], rests_on: "plate-2"}
  - {id: "fork-1", category: "fork", position: [0.0, 0.4, 0.05], rests_on: "plate-3"}
  - {id: "glass-1", category: "glass", position: [-0.22, 0.4, 0.06], contents: "water"}
  - {id: "basket-1", category: "basket", position: [-0.22, 0.62, 0.05]}
  - {id: "bread-1", category: "bread", position: [-0.22, 0.62, 0.06], in: "basket-1"}
