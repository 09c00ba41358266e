name: r1-brand-workshop
batch: reading-r1
style: brands
description: "Bench: a DeWalt drill, a Stanley tape measure, a can of WD-40, and two Makita batteries side by side behind the drill."
requests:
  - text: "the WD-40"
    targets: ["can-1"]
  - text: "a battery"
    targets: ["battery-1", "battery-2"]
  - text: "something to make holes with"
    targets: ["drill-1"]
  - text: "the tape measure"
    targets: ["tape-1"]
objects:
  - {id: "drill-1", category: "drill", position: [-0.15, 0.35, 0.08], brand: "dewalt"}
  - {id: "tape-1", category: "tape measure", position: [0.15, 0.3, 0.03], brand: "stanley"}
  - {id: "can-1", category: "can", position: [0.3, 0.5, 0.09], brand: "wd-40"}
  - {id: "battery-1", category: "battery", position: [-0.2, 0.55, 0.03], brand: "makita"}
  - {id: "battery-2", category: "battery", position: [-0.1, 0.55, 0.03], brand: "makita"}
