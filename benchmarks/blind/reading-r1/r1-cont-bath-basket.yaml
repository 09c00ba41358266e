name: r1-cont-bath-basket
batch: reading-r1
style: containers
description: "A wicker basket with three rolled towels in it. Next to the basket, on its right, a jar of bath salt, a soap dish with a bar of soap on it, and a cup with a toothbrush in it."
requests:
  - text: "a towel"
    targets: ["towel-1", "towel-2", "towel-3"]
  - text: "the soap"
    targets: ["soap-1"]
  - text: "the toothbrush"
    targets: ["tb-1"]
  - text: "the bath salt"
    targets: ["jar-1"]
objects:
  - {id: "basket-1", category: "basket", position: [-0.2, 0.4, 0.07], material: "wicker"}
  - {id: "towel-1", category: "towel", position: [-0.25, 0.4, 0.06], in: "basket-1", state: "rolled"}
  - {id: "towel-2", category: "towel", position: [-0.2, 0.4, 0.06], in: "basket-1", state: "rolled"}
  - {id: "towel-3", category: "towel", position: [-0.15, 0.4, 0.06], in: "basket-1", state: "rolled"}
  - {id: "jar-1", category: "jar", position: [0.02, 0.4, 0.06], contents: "bath salt"}
  - {id: "dish-1", category: "soap dish", position: [0.17, 0.4, 0.01]}
  - {id: "soap-1", category: "soap", position: [0.17, 0.4, 0.025], rests_on: "dish-1"}
  - {id: "cup-1", category: "cup", position: [0.32, 0.4, 0.05]}
  - {id: "tb-1", category: "toothbrush", position: [0.32, 0.4, 0.09], in: "cup-1"}
