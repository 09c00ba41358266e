name: r9b-stacks-piles-dining
batch: "reading-r9b"
style: "stacks-piles"
description: >
  After dinner the plates got stacked at the end of the table: from the bottom up, a big blue
  plate, a white one, then a small white side plate on top. Next to that stack there's a
  second pile of two bowls, the green bowl sitting inside... no, on top of the yellow one.
  A folded napkin is resting on the top bowl.
requests:
  - text: the plate on top
    targets: [plate-3]
  - text: the blue plate
    targets: [plate-1]
  - text: a white plate
    targets: [plate-2, plate-3]
  - text: the yellow bowl
    targets: [bowl-1]
  - text: the napkin
    targets: [napkin-1]
objects:
  - {id: plate-1, category: plate, color: blue, size: 3, position: [0.4, 0.3, 0.01]}
  - {id: plate-2, category: plate, color: white, size: 2, rests_on: plate-1, position: [0.4, 0.3, 0.03]}
  - {id: plate-3, category: side plate, color: white, size: 1, rests_on: plate-2, position: [0.4, 0.3, 0.05]}
  - {id: bowl-1, category: bowl, color: yellow, position: [0.2, 0.3, 0.04]}
  - {id: bowl-2, category: bowl, color: green, rests_on: bowl-1, position: [0.2, 0.3, 0.09]}
  - {id: napkin-1, category: napkin, state: folded, rests_on: bowl-2, position: [0.2, 0.3, 0.13]}
