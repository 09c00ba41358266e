name: r10a-operator-notes-workshop
batch: "reading-r10a"
style: "operator-notes"
description: >
  Workbench A. Front left: yellow cordless drill on its side, battery removed; battery sits
  directly behind the drill. Centre front: tape measure. Right side: two F-clamps, one at
  the front edge, one at the back edge. Safety glasses on the right, between the two clamps.
  Centre back: pine plank, approx. 60 cm, with a carpenter's pencil lying on it. Back left
  corner: cardboard box of wood screws, lid open.
requests:
  - text: the clamp nearest me
    targets: [clamp-1]
  - text: a clamp
    targets: [clamp-1, clamp-2]
  - text: pencil
    targets: [pencil-1]
  - text: hand me the plank
    targets: [plank-1]
  - text: the screws
    targets: [box-1]
  - text: ear defenders
    targets: []
  - text: the drill battery
    targets: [battery-1]
objects:
  - id: drill-1
    category: drill
    position: [-0.45, 0.15, 0.05]
    color: yellow
    kind: cordless
  - id: battery-1
    category: battery
    position: [-0.45, 0.3, 0.03]
  - id: tape-1
    category: tape measure
    position: [0.0, 0.15, 0.03]
  - id: clamp-1
    category: clamp
    position: [0.45, 0.1, 0.03]
    kind: f-clamp
  - id: clamp-2
    category: clamp
    position: [0.45, 0.68, 0.03]
    kind: f-clamp
  - id: glasses-1
    category: safety glasses
    position: [0.45, 0.39, 0.02]
  - id: plank-1
    category: plank
    position: [0.0, 0.6, 0.01]
    material: pine
  - id: pencil-1
    category: pencil
    position: [0.0, 0.6, 0.03]
    rests_on: plank-1
    kind: carpenter's
  - id: box-1
    category: box
    position: [-0.45, 0.66, 0.04]
    material: cardboard
    contents: wood screws
    state: open
