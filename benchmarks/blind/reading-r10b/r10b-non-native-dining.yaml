name: r10b-non-native-dining
batch: "reading-r10b"
style: "non-native"
description: >
  This is the table for the dinner. In middle we have a big plate with the
  chicken on it, and around there is four plates for the people, all white,
  two in the front near to me and two in the back. Every plate have a fork at
  left and a knife at right side, when you are looking from here. There is a
  bottle red wine near to the chicken, at the right of it, and only two glass
  for wine because my brother and his wife don't drink, they are standing at
  the back between the two plates. Salt and the pepper are at left of chicken,
  salt is the white one and pepper is black.
requests:
  - text: could you pass me a fork
    targets: [fork-1, fork-2, fork-3, fork-4]
  - text: the big plate
    targets: [plate-1]
  - text: the pepper
    targets: [shaker-2]
  - text: a wine glass
    targets: [glass-1, glass-2]
  - text: the knife beside the front left plate
    targets: [knife-1]
  - text: the wine
    targets: [bottle-1]
  - text: the chicken
    targets: [chicken-1]
objects:
  - id: plate-1
    category: plate
    position: [0.0, 0.5, 0.015]
    size: 2
  - id: chicken-1
    category: chicken
    position: [0.0, 0.5, 0.07]
    rests_on: plate-1
  - id: plate-2
    category: plate
    position: [-0.3, 0.15, 0.01]
    color: white
    size: 1
  - id: plate-3
    category: plate
    position: [0.3, 0.15, 0.01]
    color: white
    size: 1
  - id: plate-4
    category: plate
    position: [-0.3, 0.85, 0.01]
    color: white
    size: 1
  - id: plate-5
    category: plate
    position: [0.3, 0.85, 0.01]
    color: white
    size: 1
  - id: fork-1
    category: fork
    position: [-0.44, 0.15, 0.005]
  - id: knife-1
    category: knife
    position: [-0.16, 0.15, 0.005]
  - id: fork-2
    category: fork
    position: [0.16, 0.15, 0.005]
  - id: knife-2
    category: knife
    position: [0.44, 0.15, 0.005]
  - id: fork-3
    category: fork
    position: [-0.44, 0.85, 0.005]
  - id: knife-3
    category: knife
    position: [-0.16, 0.85, 0.005]
  - id: fork-4
    category: fork
    position: [0.16, 0.85, 0.005]
  - id: knife-4
    category: knife
    position: [0.44, 0.85, 0.005]
  - id: bottle-1
    category: bottle
    position: [0.22, 0.5, 0.15]
    contents: red wine
  - id: glass-1
    category: wine glass
    position: [-0.05, 0.88, 0.08]
  - id: glass-2
    category: wine glass
    position: [0.05, 0.88, 0.08]
  - id: shaker-1
    category: salt shaker
    position: [-0.2, 0.52, 0.04]
    color: white
    contents: salt
  - id: shaker-2
    category: pepper shaker
    position: [-0.2, 0.46, 0.04]
    color: black
    contents: pepper
