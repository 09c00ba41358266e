name: r4b-typos-workshop
batch: "reading-r4b"
style: "typos"
description: >
  Ther's a hamer on the bench, left side, and a box of screws rigth next to it. Two
  screwdrivers in teh middle, the red one is bigger then the yelow one. Tape mesure
  is at the back, with a pair of pliars. I also left a cofee mug there, its empty
  now. Saftey goggles are at the rigth edge.
requests:
  - text: the small screwdriver
    targets: [screwdriver-2]
  - text: a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: pliers
    targets: [pliers-1]
  - text: the screws
    targets: [box-1]
  - text: the mug
    targets: [mug-1]
  - text: goggles
    targets: [goggles-1]
objects:
  - {id: hammer-1, category: hammer, position: [-0.45, 0.35, 0.02]}
  - {id: box-1, category: box, contents: screws, position: [-0.32, 0.35, 0.03]}
  - {id: screwdriver-1, category: screwdriver, color: red, size: 2, position: [-0.02, 0.35, 0.015]}
  - {id: screwdriver-2, category: screwdriver, color: yellow, size: 1, position: [0.05, 0.32, 0.015]}
  - {id: tape-measure-1, category: tape measure, position: [-0.05, 0.70, 0.03]}
  - {id: pliers-1, category: pliers, position: [0.08, 0.70, 0.01]}
  - {id: mug-1, category: mug, kind: coffee, state: empty, position: [0.25, 0.50, 0.05]}
  - {id: goggles-1, category: safety goggles, position: [0.55, 0.40, 0.03]}
