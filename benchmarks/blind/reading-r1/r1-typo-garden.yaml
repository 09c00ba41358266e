name: r1-typo-garden
batch: reading-r1
style: typos
description: "on the garden tabel: a waterring can, thre plant pots in a row, the midle one has a tomatto plant and the other two are empyt. a pair of secateurs is in frunt of the pots."
requests:
  - text: "an empty pot"
    targets: ["pot-1", "pot-3"]
  - text: "the pot with the tomato plant"
    targets: ["pot-2"]
  - text: "the secateurs"
    targets: ["secateurs-1"]
  - text: "the watering can"
    targets: ["wcan-1"]
objects:
  - {id: "wcan-1", category: "watering can", position: [-0.4, 0.45, 0.12]}
  - {id: "pot-1", category: "plant pot", position: [-0.12, 0.55, 0.06], state: "empty"}
  - {id: "pot-2", category: "plant pot", position: [0.0, 0.55, 0.06], plant: "tomato"}
  - {id: "pot-3", category: "plant pot", position: [0.12, 0.55, 0.06], state: "empty"}
  - {id: "secateurs-1", category: "secateurs", position: [0.0, 0.35, 0.015]}
