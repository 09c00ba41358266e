name: "r2-ops-bathroom-shelf"
batch: "reading-r2"
style: "operator-notes"
description: "Bathroom shelf, 0.60 m wide, 0.20 m deep. Measured from the left end: tube of hand cream at 0.05 m; glass jar of cotton pads at 0.15 m; two rolled towels side by side at 0.30 m and 0.40 m, blue then grey; perfume bottle at 0.52 m. Small mirror propped against the wall directly behind the towels. Nail clippers lying in front of the perfume."
requests:
  - text: "the grey towel"
    targets: ["towel-grey"]
  - text: "a towel"
    targets: ["towel-blue", "towel-grey"]
  - text: "the perfume"
    targets: ["bottle-1"]
  - text: "something for dry hands"
    targets: ["tube-1"]
objects:
  - id: "tube-1"
    category: "tube"
    position: [-0.25, 0.1, 0.02]
    contents: "hand cream"
  - id: "jar-1"
    category: "jar"
    position: [-0.15, 0.1, 0.05]
    material: "glass"
    contents: "cotton pad"
  - id: "towel-blue"
    category: "towel"
    position: [0.0, 0.1, 0.05]
    color: "blue"
    state: "rolled"
  - id: "towel-grey"
    category: "towel"
    position: [0.1, 0.1, 0.05]
    color: "grey"
    state: "rolled"
  - id: "bottle-1"
    category: "bottle"
    position: [0.22, 0.1, 0.06]
    contents: "perfume"
  - id: "mirror-1"
    category: "mirror"
    position: [0.05, 0.18, 0.1]
  - id: "clippers-1"
    category: "nail clippers"
    position: [0.22, 0.03, 0.005]
