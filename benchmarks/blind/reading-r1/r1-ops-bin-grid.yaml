name: r1-ops-bin-grid
batch: reading-r1
style: operator-notes
description: "Parts bins, grid 4 cols x 3 rows, pitch 12 cm both ways. Cols A-D from left, rows 1-3 from front; A1 centre at (-18, 25) cm. Bins B2 and D3 open, all others closed. C1 holds one bolt. A3 holds two washers. Marker pen on the table 10 cm in front of A1."
requests:
  - text: "the open bin at the back right"
    targets: ["bin-D3"]
  - text: "an open bin"
    targets: ["bin-B2", "bin-D3"]
  - text: "a washer"
    targets: ["washer-1", "washer-2"]
  - text: "the bolt"
    targets: ["bolt-1"]
objects:
  - {id: "bin-A1", category: "bin", position: [-0.18, 0.25, 0.03], state: "closed"}
  - {id: "bin-A2", category: "bin", position: [-0.18, 0.37, 0.03], state: "closed"}
  - {id: "bin-A3", category: "bin", position: [-0.18, 0.49, 0.03], state: "closed"}
  - {id: "bin-B1", category: "bin", position: [-0.06, 0.25, 0.03], state: "closed"}
  - {id: "bin-B2", category: "bin", position: [-0.06, 0.37, 0.03], state: "open"}
  - {id: "bin-B3", category: "bin", position: [-0.06, 0.49, 0.03], state: "closed"}
  - {id: "bin-C1", category: "bin", position: [0.06, 0.25, 0.03], state: "closed"}
  - {id: "bin-C2", category: "bin", position: [0.06, 0.37, 0.03], state: "closed"}
  - {id: "bin-C3", category: "bin", position: [0.06, 0.49, 0.03], state: "closed"}
  - {id: "bin-D1", category: "bin", position: [0.18, 0.25, 0.03], state: "closed"}
  - {id: "bin-D2", category: "bin", position: [0.18, 0.37, 0.03], state: "closed"}
  - {id: "bin-D3", category: "bin", position: [0.18, 0.49, 0.03], state: "open"}
  - {id: "bolt-1", category: "bolt", position: [0.06, 0.25, 0.015], in: "bin-C1"}
  - {id: "washer-1", category: "washer", position: [-0.19, 0.49, 0.005], in: "bin-A3"}
  - {id: "washer-2", category: "washer", position: [-0.17, 0.49, 0.005], in: "bin-A3"}
  - {id: "marker-1", category: "marker", position: [-0.18, 0.15, 0.01]}
