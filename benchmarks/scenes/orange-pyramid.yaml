name: orange-pyramid
description: >
  Thirty oranges are stacked in a pyramid: sixteen in a four by four square at the bottom,
  nine in a three by three square on them, then four in a two by two square, and one
  orange at the top.
requests:
  - text: bring me an orange
    targets: [or-0-00, or-0-01, or-0-02, or-0-03, or-0-10, or-0-11, or-0-12, or-0-13, or-0-20, or-0-21, or-0-22, or-0-23, or-0-30, or-0-31, or-0-32, or-0-33, or-1-00, or-1-01, or-1-02, or-1-10, or-1-11, or-1-12, or-1-20, or-1-21, or-1-22, or-2-00, or-2-01, or-2-10, or-2-11, or-3-00]
objects:
  - {id: or-0-00, category: orange, position: [-0.12, 0.33, 0.04], color: orange}
  - {id: or-0-01, category: orange, position: [-0.04, 0.33, 0.04], color: orange}
  - {id: or-0-02, category: orange, position: [0.04, 0.33, 0.04], color: orange}
  - {id: or-0-03, category: orange, position: [0.12, 0.33, 0.04], color: orange}
  - {id: or-0-10, category: orange, position: [-0.12, 0.41, 0.04], color: orange}
  - {id: or-0-11, category: orange, position: [-0.04, 0.41, 0.04], color: orange}
  - {id: or-0-12, category: orange, position: [0.04, 0.41, 0.04], color: orange}
  - {id: or-0-13, category: orange, position: [0.12, 0.41, 0.04], color: orange}
  - {id: or-0-20, category: orange, position: [-0.12, 0.49, 0.04], color: orange}
  - {id: or-0-21, category: orange, position: [-0.04, 0.49, 0.04], color: orange}
  - {id: or-0-22, category: orange, position: [0.04, 0.49, 0.04], color: orange}
  - {id: or-0-23, category: orange, position: [0.12, 0.49, 0.04], color: orange}
  - {id: or-0-30, category: orange, position: [-0.12, 0.57, 0.04], color: orange}
  - {id: or-0-31, category: orange, position: [-0.04, 0.57, 0.04], color: orange}
  - {id: or-0-32, category: orange, position: [0.04, 0.57, 0.04], color: orange}
  - {id: or-0-33, category: orange, position: [0.12, 0.57, 0.04], color: orange}
  - {id: or-1-00, category: orange, position: [-0.08, 0.37, 0.097], rests_on: [or-0-00, or-0-01, or-0-10, or-0-11], color: orange}
  - {id: or-1-01, category: orange, position: [0.0, 0.37, 0.097], rests_on: [or-0-01, or-0-02, or-0-11, or-0-12], color: orange}
  - {id: or-1-02, category: orange, position: [0.08, 0.37, 0.097], rests_on: [or-0-02, or-0-03, or-0-12, or-0-13], color: orange}
  - {id: or-1-10, category: orange, position: [-0.08, 0.45, 0.097], rests_on: [or-0-10, or-0-11, or-0-20, or-0-21], color: orange}
  - {id: or-1-11, category: orange, position: [0.0, 0.45, 0.097], rests_on: [or-0-11, or-0-12, or-0-21, or-0-22], color: orange}
  - {id: or-1-12, category: orange, position: [0.08, 0.45, 0.097], rests_on: [or-0-12, or-0-13, or-0-22, or-0-23], color: orange}
  - {id: or-1-20, category: orange, position: [-0.08, 0.53, 0.097], rests_on: [or-0-20, or-0-21, or-0-30, or-0-31], color: orange}
  - {id: or-1-21, category: orange, position: [0.0, 0.53, 0.097], rests_on: [or-0-21, or-0-22, or-0-31, or-0-32], color: orange}
  - {id: or-1-22, category: orange, position: [0.08, 0.53, 0.097], rests_on: [or-0-22, or-0-23, or-0-32, or-0-33], color: orange}
  - {id: or-2-00, category: orange, position: [-0.04, 0.41, 0.154], rests_on: [or-1-00, or-1-01, or-1-10, or-1-11], color: orange}
  - {id: or-2-01, category: orange, position: [0.04, 0.41, 0.154], rests_on: [or-1-01, or-1-02, or-1-11, or-1-12], color: orange}
  - {id: or-2-10, category: orange, position: [-0.04, 0.49, 0.154], rests_on: [or-1-10, or-1-11, or-1-20, or-1-21], color: orange}
  - {id: or-2-11, category: orange, position: [0.04, 0.49, 0.154], rests_on: [or-1-11, or-1-12, or-1-21, or-1-22], color: orange}
  - {id: or-3-00, category: orange, position: [0.0, 0.45, 0.211], rests_on: [or-2-00, or-2-01, or-2-10, or-2-11], color: orange}
