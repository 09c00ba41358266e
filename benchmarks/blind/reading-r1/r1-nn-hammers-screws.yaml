name: r1-nn-hammers-screws
batch: reading-r1
style: non-native
description: "At the workbench you find one saw, two hammer, a big and a small, and between of the hammers a little box with screws, not so many, I count five. Behind of everything is a lamp, it is switched on."
requests:
  - text: "the small hammer"
    targets: ["hammer-small"]
  - text: "a screw"
    targets: ["screw-1", "screw-2", "screw-3", "screw-4", "screw-5"]
  - text: "the lamp"
    targets: ["lamp-1"]
  - text: "a hammer"
    targets: ["hammer-big", "hammer-small"]
objects:
  - {id: "saw-1", category: "saw", position: [-0.38, 0.35, 0.01]}
  - {id: "hammer-big", category: "hammer", position: [-0.16, 0.35, 0.02], size: 2}
  - {id: "box-1", category: "box", position: [0.0, 0.35, 0.02]}
  - {id: "screw-1", category: "screw", position: [-0.03, 0.35, 0.01], in: "box-1"}
  - {id: "screw-2", category: "screw", position: [-0.015, 0.35, 0.01], in: "box-1"}
  - {id: "screw-3", category: "screw", position: [0.0, 0.35, 0.01], in: "box-1"}
  - {id: "screw-4", category: "screw", position: [0.015, 0.35, 0.01], in: "box-1"}
  - {id: "screw-5", category: "screw", position: [0.03, 0.35, 0.01], in: "box-1"}
  - {id: "hammer-small", category: "hammer", position: [0.16, 0.35, 0.015], size: 1}
  - {id: "lamp-1", category: "lamp", position: [0.0, 0.65, 0.15], state: "on"}
