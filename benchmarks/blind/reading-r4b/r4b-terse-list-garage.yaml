name: r4b-terse-list-garage
batch: "reading-r4b"
style: "terse-list"
description: >
  hammer. tape measure. box of nails. two screwdrivers, one flathead one phillips.
  oil can, flashlight, pliers
requests:
  - text: the phillips screwdriver
    targets: [screwdriver-2]
  - text: a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: I need the nails
    targets: [box-1]
  - text: hammer
    targets: [hammer-1]
  - text: pass the torch
    targets: [flashlight-1]
  - text: something to grip this nut with
    targets: [pliers-1]
objects:
  - {id: hammer-1, category: hammer, position: [-0.40, 0.30, 0.02]}
  - {id: tape-measure-1, category: tape measure, position: [-0.15, 0.45, 0.03]}
  - {id: box-1, category: box, contents: nails, position: [0.05, 0.60, 0.03]}
  - {id: screwdriver-1, category: screwdriver, kind: flathead, position: [0.20, 0.20, 0.015]}
  - {id: screwdriver-2, category: screwdriver, kind: phillips, position: [0.25, 0.25, 0.015]}
  - {id: oilcan-1, category: oil can, position: [0.45, 0.60, 0.07]}
  - {id: flashlight-1, category: flashlight, position: [-0.30, 0.65, 0.02]}
  - {id: pliers-1, category: pliers, position: [0.40, 0.30, 0.01]}
