name: r1-typo-workshop
batch: reading-r1
style: typos
description: "on the bench theres a hamer, a scredriver, a wrentch, and a box with four bolts inside. safty goggles are behind the box. the hamer is on the left of everthing."
requests:
  - text: "a bolt"
    targets: ["bolt-1", "bolt-2", "bolt-3", "bolt-4"]
  - text: "the screwdriver"
    targets: ["sd-1"]
  - text: "the safety goggles"
    targets: ["goggles-1"]
  - text: "the wrench"
    targets: ["wrench-1"]
objects:
  - {id: "hammer-1", category: "hammer", position: [-0.35, 0.35, 0.02]}
  - {id: "sd-1", category: "screwdriver", position: [-0.18, 0.35, 0.015]}
  - {id: "wrench-1", category: "wrench", position: [-0.05, 0.35, 0.01]}
  - {id: "box-1", category: "box", position: [0.15, 0.35, 0.025]}
  - {id: "bolt-1", category: "bolt", position: [0.13, 0.35, 0.015], in: "box-1"}
  - {id: "bolt-2", category: "bolt", position: [0.145, 0.35, 0.015], in: "box-1"}
  - {id: "bolt-3", category: "bolt", position: [0.16, 0.35, 0.015], in: "box-1"}
  - {id: "bolt-4", category: "bolt", position: [0.175, 0.35, 0.015], in: "box-1"}
  - {id: "goggles-1", category: "safety goggles", position: [0.15, 0.55, 0.03]}
