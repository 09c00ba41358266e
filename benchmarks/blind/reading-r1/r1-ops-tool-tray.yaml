name: r1-ops-tool-tray
batch: reading-r1
style: operator-notes
description: "Tray centred, ~40 cm out from front edge, ~30 cm wide. In tray: 3 hex keys, parallel, 4 cm apart. Hammer 12 cm left of tray's left edge, handle pointing at user. Right of tray: two wrenches side by side, the smaller (10 mm) nearer the user, the larger (13 mm) ~10 cm further out. Roll of tape 20 cm behind tray."
requests:
  - text: "a hex key"
    targets: ["hex-1", "hex-2", "hex-3"]
  - text: "the larger wrench"
    targets: ["wrench-13"]
  - text: "the hammer"
    targets: ["hammer-1"]
  - text: "a wrench"
    targets: ["wrench-10", "wrench-13"]
objects:
  - {id: "tray-1", category: "tray", position: [0.0, 0.4, 0.01]}
  - {id: "hex-1", category: "hex key", position: [-0.04, 0.4, 0.015], in: "tray-1"}
  - {id: "hex-2", category: "hex key", position: [0.0, 0.4, 0.015], in: "tray-1"}
  - {id: "hex-3", category: "hex key", position: [0.04, 0.4, 0.015], in: "tray-1"}
  - {id: "hammer-1", category: "hammer", position: [-0.27, 0.4, 0.02]}
  - {id: "wrench-10", category: "wrench", position: [0.26, 0.35, 0.01], size: 1}
  - {id: "wrench-13", category: "wrench", position: [0.26, 0.45, 0.01], size: 2}
  - {id: "tape-1", category: "tape", position: [0.0, 0.6, 0.025]}
