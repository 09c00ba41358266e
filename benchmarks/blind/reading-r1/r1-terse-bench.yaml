name: r1-terse-bench
batch: reading-r1
style: terse-list
description: "Workbench. Hammer, two screwdrivers (one flathead, one Phillips), tape measure, can of oil, safety glasses."
requests:
  - text: "a screwdriver"
    targets: ["sd-flat", "sd-phil"]
  - text: "the Phillips screwdriver"
    targets: ["sd-phil"]
  - text: "something to measure with"
    targets: ["tape-1"]
objects:
  - {id: "hammer-1", category: "hammer", position: [-0.3, 0.4, 0.02]}
  - {id: "sd-flat", category: "screwdriver", position: [-0.12, 0.35, 0.015], kind: "flathead"}
  - {id: "sd-phil", category: "screwdriver", position: [-0.04, 0.42, 0.015], kind: "phillips"}
  - {id: "tape-1", category: "tape measure", position: [0.1, 0.3, 0.03]}
  - {id: "can-oil", category: "can", position: [0.25, 0.5, 0.06], contents: "oil"}
  - {id: "glasses-1", category: "safety glasses", position: [0.32, 0.3, 0.02]}
