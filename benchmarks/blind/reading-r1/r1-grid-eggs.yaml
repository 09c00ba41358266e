name: r1-grid-eggs
batch: reading-r1
style: rows-grids
description: "Six eggs in two rows of three; the front row is brown, the back row white. A small egg cup sits to the right of the rows."
requests:
  - text: "a white egg"
    targets: ["egg-b1", "egg-b2", "egg-b3"]
  - text: "the brown egg on the left"
    targets: ["egg-f1"]
  - text: "the egg at the back on the right"
    targets: ["egg-b3"]
  - text: "the egg cup"
    targets: ["eggcup-1"]
objects:
  - {id: "egg-f1", category: "egg", position: [-0.06, 0.3, 0.025], color: "brown"}
  - {id: "egg-f2", category: "egg", position: [0.0, 0.3, 0.025], color: "brown"}
  - {id: "egg-f3", category: "egg", position: [0.06, 0.3, 0.025], color: "brown"}
  - {id: "egg-b1", category: "egg", position: [-0.06, 0.38, 0.025], color: "white"}
  - {id: "egg-b2", category: "egg", position: [0.0, 0.38, 0.025], color: "white"}
  - {id: "egg-b3", category: "egg", position: [0.06, 0.38, 0.025], color: "white"}
  - {id: "eggcup-1", category: "egg cup", position: [0.18, 0.34, 0.03]}
