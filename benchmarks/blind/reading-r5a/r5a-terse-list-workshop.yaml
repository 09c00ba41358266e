name: r5a-terse-list-workshop
batch: "reading-r5a"
style: "terse-list"
description: >
  hammer, three screwdrivers (red handles), tape measure, box of nails,
  pliers, carpenter's pencil, safety glasses, coil of wire
requests:
  - text: grab me a screwdriver
    targets: [screwdriver-1, screwdriver-2, screwdriver-3]
  - text: the nails
    targets: [box-1]
  - text: pliers please
    targets: [pliers-1]
  - text: something to measure with
    targets: [tape-measure-1]
  - text: the pencil
    targets: [pencil-1]
  - text: give me the safety glasses
    targets: [glasses-1]
objects:
  - {id: hammer-1, category: hammer, position: [-0.45, 0.30, 0.02]}
  - {id: screwdriver-1, category: screwdriver, position: [-0.20, 0.15, 0.015], color: red}
  - {id: screwdriver-2, category: screwdriver, position: [-0.15, 0.15, 0.015], color: red}
  - {id: screwdriver-3, category: screwdriver, position: [-0.10, 0.15, 0.015], color: red}
  - {id: tape-measure-1, category: tape measure, position: [0.05, 0.35, 0.03]}
  - {id: box-1, category: box, position: [0.25, 0.50, 0.03], contents: nails}
  - {id: pliers-1, category: pliers, position: [0.20, 0.15, 0.01]}
  - {id: pencil-1, category: pencil, position: [0.35, 0.20, 0.005], kind: "carpenter's"}
  - {id: glasses-1, category: safety glasses, position: [0.45, 0.40, 0.02]}
  - {id: wire-1, category: wire, position: [-0.30, 0.55, 0.02], state: coiled}
