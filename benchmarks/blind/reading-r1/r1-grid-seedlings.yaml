name: r1-grid-seedlings
batch: reading-r1
style: rows-grids
description: "Eight seedling pots in two rows of four on the garden table. The back row are tomato seedlings, the front row basil. The two pots at the ends of the front row are cracked. A watering can stands to the right of the rows."
requests:
  - text: "a basil pot"
    targets: ["pot-f1", "pot-f2", "pot-f3", "pot-f4"]
  - text: "a cracked pot"
    targets: ["pot-f1", "pot-f4"]
  - text: "the second tomato pot from the left"
    targets: ["pot-b2"]
  - text: "the watering can"
    targets: ["wcan-1"]
objects:
  - {id: "pot-f1", category: "pot", position: [-0.18, 0.35, 0.05], plant: "basil", state: "cracked"}
  - {id: "pot-f2", category: "pot", position: [-0.06, 0.35, 0.05], plant: "basil"}
  - {id: "pot-f3", category: "pot", position: [0.06, 0.35, 0.05], plant: "basil"}
  - {id: "pot-f4", category: "pot", position: [0.18, 0.35, 0.05], plant: "basil", state: "cracked"}
  - {id: "pot-b1", category: "pot", position: [-0.18, 0.47, 0.05], plant: "tomato"}
  - {id: "pot-b2", category: "pot", position: [-0.06, 0.47, 0.05], plant: "tomato"}
  - {id: "pot-b3", category: "pot", position: [0.06, 0.47, 0.05], plant: "tomato"}
  - {id: "pot-b4", category: "pot", position: [0.18, 0.47, 0.05], plant: "tomato"}
  - {id: "wcan-1", category: "watering can", position: [0.38, 0.41, 0.12]}
