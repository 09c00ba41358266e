name: plum-pyramid
description: >
  Fourteen purple plums form a pyramid on the table. The bottom layer is a three by three
  square of nine plums, four plums lie on them in a two by two square, and one plum
  sits at the top.
requests:
  - text: bring me a plum
    targets: [p-b-00, p-b-01, p-b-02, p-b-03, p-b-04, p-b-05, p-b-06, p-b-07, p-b-08, p-m-00, p-m-01, p-m-02, p-m-03, p-t-00]
objects:
  - {id: p-b-00, category: plum, position: [-0.06, 0.34, 0.03], color: purple}
  - {id: p-b-01, category: plum, position: [0.00, 0.34, 0.03], color: purple}
  - {id: p-b-02, category: plum, position: [0.06, 0.34, 0.03], color: purple}
  - {id: p-b-03, category: plum, position: [-0.06, 0.40, 0.03], color: purple}
  - {id: p-b-04, category: plum, position: [0.00, 0.40, 0.03], color: purple}
  - {id: p-b-05, category: plum, position: [0.06, 0.40, 0.03], color: purple}
  - {id: p-b-06, category: plum, position: [-0.06, 0.46, 0.03], color: purple}
  - {id: p-b-07, category: plum, position: [0.00, 0.46, 0.03], color: purple}
  - {id: p-b-08, category: plum, position: [0.06, 0.46, 0.03], color: purple}
  - {id: p-m-00, category: plum, position: [-0.03, 0.37, 0.075], rests_on: [p-b-00, p-b-01, p-b-03, p-b-04], color: purple}
  - {id: p-m-01, category: plum, position: [0.03, 0.37, 0.075], rests_on: [p-b-01, p-b-02, p-b-04, p-b-05], color: purple}
  - {id: p-m-02, category: plum, position: [-0.03, 0.43, 0.075], rests_on: [p-b-03, p-b-04, p-b-06, p-b-07], color: purple}
  - {id: p-m-03, category: plum, position: [0.03, 0.43, 0.075], rests_on: [p-b-04, p-b-05, p-b-07, p-b-08], color: purple}
  - {id: p-t-00, category: plum, position: [0.00, 0.40, 0.12], rests_on: [p-m-00, p-m-01, p-m-02, p-m-03], color: purple}
