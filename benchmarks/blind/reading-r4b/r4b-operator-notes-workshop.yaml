name: r4b-operator-notes-workshop
batch: "reading-r4b"
style: "operator-notes"
description: >
  Workbench, viewed from front. Far left, rear: bench vise, bolted down. Near left
  corner: cordless drill, battery attached, bit in chuck. Centre: sheet of plywood
  approx 40 x 30 cm; on it, left to right: tape measure (yellow), pencil, square.
  Right side, front to back: tin of wood screws (lid off), tin of washers (lid on),
  tin of nails (lid on). Rear right corner: safety glasses. Front right: sandpaper,
  3 sheets stacked.
requests:
  - text: the screws
    targets: [tin-1]
  - text: a tin that still has its lid on
    targets: [tin-2, tin-3]
  - text: the pencil
    targets: [pencil-1]
  - text: top sheet of sandpaper
    targets: [sandpaper-3]
  - text: a sheet of sandpaper
    targets: [sandpaper-1, sandpaper-2, sandpaper-3]
  - text: the drill
    targets: [drill-1]
  - text: the plywood sheet
    targets: [plywood-1]
objects:
  - {id: vise-1, category: vise, state: bolted down, position: [-0.55, 0.55, 0.08]}
  - {id: drill-1, category: drill, kind: cordless, position: [-0.45, 0.12, 0.10]}
  - {id: plywood-1, category: plywood, position: [0.0, 0.40, 0.005]}
  - {id: tape-measure-1, category: tape measure, color: yellow, rests_on: plywood-1, position: [-0.10, 0.40, 0.03]}
  - {id: pencil-1, category: pencil, rests_on: plywood-1, position: [0.0, 0.38, 0.015]}
  - {id: square-1, category: square, rests_on: plywood-1, position: [0.10, 0.42, 0.015]}
  - {id: tin-1, category: tin, contents: wood screws, state: lid off, position: [0.45, 0.15, 0.04]}
  - {id: tin-2, category: tin, contents: washers, state: "lid on", position: [0.45, 0.35, 0.04]}
  - {id: tin-3, category: tin, contents: nails, state: "lid on", position: [0.45, 0.55, 0.04]}
  - {id: glasses-1, category: safety glasses, position: [0.45, 0.72, 0.03]}
  - {id: sandpaper-1, category: sandpaper, position: [0.25, 0.10, 0.0005]}
  - {id: sandpaper-2, category: sandpaper, rests_on: sandpaper-1, position: [0.25, 0.10, 0.0015]}
  - {id: sandpaper-3, category: sandpaper, rests_on: sandpaper-2, position: [0.25, 0.10, 0.0025]}
