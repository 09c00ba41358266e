name: r6b-rows-grids-lab-bench
batch: "reading-r6b"
style: "rows-grids"
description: >
  Sample vials are set out in a grid on the bench, three columns by two rows.
  Every vial in the front row has a red cap and every vial in the back row a
  blue one. In both rows they go 10 mL, 20 mL, 50 mL from left to right. The
  middle vial of the back row is empty; the other five all have clear solution
  in them. A marker pen and a box of labels sit to the right of the grid.
requests:
  - text: the biggest blue-capped vial
    targets: [vial-b3]
  - text: a vial with a red cap
    targets: [vial-f1, vial-f2, vial-f3]
  - text: the empty vial
    targets: [vial-b2]
  - text: the little one at the front left
    targets: [vial-f1]
  - text: a 20 mL vial
    targets: [vial-f2, vial-b2]
  - text: the marker
    targets: [marker-1]
objects:
  - id: vial-f1
    category: vial
    position: [-0.10, 0.20, 0.03]
    cap: red
    volume: 10 mL
    size: 1
    contents: clear solution
  - id: vial-f2
    category: vial
    position: [0.00, 0.20, 0.035]
    cap: red
    volume: 20 mL
    size: 2
    contents: clear solution
  - id: vial-f3
    category: vial
    position: [0.10, 0.20, 0.045]
    cap: red
    volume: 50 mL
    size: 3
    contents: clear solution
  - id: vial-b1
    category: vial
    position: [-0.10, 0.32, 0.03]
    cap: blue
    volume: 10 mL
    size: 1
    contents: clear solution
  - id: vial-b2
    category: vial
    position: [0.00, 0.32, 0.035]
    cap: blue
    volume: 20 mL
    size: 2
    state: empty
  - id: vial-b3
    category: vial
    position: [0.10, 0.32, 0.045]
    cap: blue
    volume: 50 mL
    size: 3
    contents: clear solution
  - id: marker-1
    category: marker
    position: [0.25, 0.22, 0.008]
  - id: box-1
    category: box
    position: [0.28, 0.32, 0.02]
    contents: labels
