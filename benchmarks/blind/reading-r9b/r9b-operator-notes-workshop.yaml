name: r9b-operator-notes-workshop
batch: "reading-r9b"
style: "operator-notes"
description: >
  Workbench. 2 hammers at the left edge, claw hammer in front, ball-peen behind it. Tape
  measure centre front. Box of screws centre back, lid off. Cordless drill on the right,
  battery attached; spare battery to its right. Safety goggles on top of the screw box lid,
  which is lying flat just left of the box.
requests:
  - text: give me the claw hammer
    targets: [hammer-1]
  - text: the hammer at the back
    targets: [hammer-2]
  - text: a hammer
    targets: [hammer-1, hammer-2]
  - text: spare battery
    targets: [battery-1]
  - text: the lid of the screw box
    targets: [lid-1]
  - text: the goggles
    targets: [goggles-1]
objects:
  - {id: hammer-1, category: hammer, kind: claw, position: [-0.45, 0.15, 0.02]}
  - {id: hammer-2, category: hammer, kind: ball-peen, position: [-0.45, 0.35, 0.02]}
  - {id: tape-1, category: tape measure, position: [0.0, 0.12, 0.03]}
  - {id: box-1, category: box, contents: screws, position: [0.0, 0.5, 0.04]}
  - {id: lid-1, category: lid, position: [-0.15, 0.5, 0.005]}
  - {id: goggles-1, category: safety goggles, rests_on: lid-1, position: [-0.15, 0.5, 0.03]}
  - {id: drill-1, category: drill, kind: cordless, position: [0.3, 0.3, 0.08]}
  - {id: battery-1, category: battery, state: spare, position: [0.45, 0.3, 0.03]}
