name: r8a-digits-workshop
batch: "reading-r8a"
style: "digits"
description: >
  Sorting out the bench in the garage. 6 wood screws in a saucer, 2 brass hinges next to it. 1 tube
  of wood glue. A pair of pliers. 3 sheets of sandpaper laid out left to right, 80, 120 and 240 grit.
  A couple of orange clamps at the back and 1 carpenter's pencil.
requests:
  - text: a screw
    targets: [screw-1, screw-2, screw-3, screw-4, screw-5, screw-6]
  - text: the 120 grit sandpaper
    targets: [sandpaper-2]
  - text: a sheet of sandpaper
    targets: [sandpaper-1, sandpaper-2, sandpaper-3]
  - text: the finest sandpaper you've got
    targets: [sandpaper-3]
  - text: one of the clamps
    targets: [clamp-1, clamp-2]
  - text: pass the glue
    targets: [tube-1]
  - text: a hinge
    targets: [hinge-1, hinge-2]
objects:
  - {id: saucer-1, category: saucer, position: [-0.35, 0.30, 0.01]}
  - {id: screw-1, category: screw, position: [-0.37, 0.29, 0.015], in: saucer-1, kind: wood}
  - {id: screw-2, category: screw, position: [-0.35, 0.29, 0.015], in: saucer-1, kind: wood}
  - {id: screw-3, category: screw, position: [-0.33, 0.29, 0.015], in: saucer-1, kind: wood}
  - {id: screw-4, category: screw, position: [-0.37, 0.31, 0.015], in: saucer-1, kind: wood}
  - {id: screw-5, category: screw, position: [-0.35, 0.31, 0.015], in: saucer-1, kind: wood}
  - {id: screw-6, category: screw, position: [-0.33, 0.31, 0.015], in: saucer-1, kind: wood}
  - {id: hinge-1, category: hinge, position: [-0.22, 0.30, 0.005], material: brass}
  - {id: hinge-2, category: hinge, position: [-0.18, 0.30, 0.005], material: brass}
  - {id: tube-1, category: tube, position: [0.05, 0.40, 0.015], contents: wood glue}
  - {id: pliers-1, category: pliers, position: [0.20, 0.40, 0.01]}
  - {id: sandpaper-1, category: sandpaper, position: [-0.20, 0.15, 0.001], grit: "80"}
  - {id: sandpaper-2, category: sandpaper, position: [0.00, 0.15, 0.001], grit: "120"}
  - {id: sandpaper-3, category: sandpaper, position: [0.20, 0.15, 0.001], grit: "240"}
  - {id: clamp-1, category: clamp, position: [-0.10, 0.70, 0.03], color: orange}
  - {id: clamp-2, category: clamp, position: [0.10, 0.70, 0.03], color: orange}
  - {id: pencil-1, category: pencil, position: [0.40, 0.25, 0.005], kind: carpenter's}
