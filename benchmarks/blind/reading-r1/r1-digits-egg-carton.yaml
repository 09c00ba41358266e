name: r1-digits-egg-carton
batch: reading-r1
style: digits
description: "A dozen eggs in an open carton, 2 rows of 6. A pair of spoons to the right of the carton, and 3 bowls lined up behind it."
requests:
  - text: "an egg"
    targets: ["egg-1", "egg-2", "egg-3", "egg-4", "egg-5", "egg-6", "egg-7", "egg-8", "egg-9", "egg-10", "egg-11", "egg-12"]
  - text: "a spoon"
    targets: ["spoon-1", "spoon-2"]
  - text: "a bowl"
    targets: ["bowl-1", "bowl-2", "bowl-3"]
  - text: "the egg carton"
    targets: ["carton-1"]
objects:
  - {id: "carton-1", category: "carton", position: [0.0, 0.35, 0.03], state: "open"}
  - {id: "egg-1", category: "egg", position: [-0.125, 0.325, 0.04], in: "carton-1"}
  - {id: "egg-2", category: "egg", position: [-0.075, 0.325, 0.04], in: "carton-1"}
  - {id: "egg-3", category: "egg", position: [-0.025, 0.325, 0.04], in: "carton-1"}
  - {id: "egg-4", category: "egg", position: [0.025, 0.325, 0.04], in: "carton-1"}
  - {id: "egg-5", category: "egg", position: [0.075, 0.325, 0.04], in: "carton-1"}
  - {id: "egg-6", category: "egg", position: [0.125, 0.325, 0.04], in: "carton-1"}
  - {id: "egg-7", category: "egg", position: [-0.125, 0.375, 0.04], in: "carton-1"}
  - {id: "egg-8", category: "egg", position: [-0.075, 0.375, 0.04], in: "carton-1"}
  - {id: "egg-9", category: "egg", position: [-0.025, 0.375, 0.04], in: "carton-1"}
  - {id: "egg-10", category: "egg", position: [0.025, 0.375, 0.04], in: "carton-1"}
  - {id: "egg-11", category: "egg", position: [0.075, 0.375, 0.04], in: "carton-1"}
  - {id: "egg-12", category: "egg", position: [0.125, 0.375, 0.04], in: "carton-1"}
  - {id: "spoon-1", category: "spoon", position: [0.26, 0.32, 0.01]}
  - {id: "spoon-2", category: "spoon", position: [0.26, 0.38, 0.01]}
  - {id: "bowl-1", category: "bowl", position: [-0.15, 0.56, 0.035]}
  - {id: "bowl-2", category: "bowl", position: [0.0, 0.56, 0.035]}
  - {id: "bowl-3", category: "bowl", position: [0.15, 0.56, 0.035]}
