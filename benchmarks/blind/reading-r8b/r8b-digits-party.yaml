name: r8b-digits-party
batch: "reading-r8b"
style: "digits"
description: >
  Sam's 7th birthday table, all set: a dozen cupcakes on 2 plates, 6 on each.
  Left plate = vanilla, right plate = chocolate. 1 jug of lemonade at the
  back, 3 party hats in front of the plates, a pair of scissors for the
  ribbon, and a couple of balloons that haven't been blown up yet.
requests:
  - text: a chocolate cupcake
    targets: [cupcake-7, cupcake-8, cupcake-9, cupcake-10, cupcake-11, cupcake-12]
  - text: one of the vanilla ones
    targets: [cupcake-1, cupcake-2, cupcake-3, cupcake-4, cupcake-5, cupcake-6]
  - text: the lemonade
    targets: [jug-1]
  - text: a party hat
    targets: [hat-1, hat-2, hat-3]
  - text: scissors
    targets: [scissors-1]
  - text: give me a balloon
    targets: [balloon-1, balloon-2]
objects:
  - id: plate-1
    category: plate
    position: [-0.25, 0.4, 0.01]
  - id: plate-2
    category: plate
    position: [0.25, 0.4, 0.01]
  - id: cupcake-1
    category: cupcake
    flavor: vanilla
    rests_on: plate-1
    position: [-0.31, 0.37, 0.04]
  - id: cupcake-2
    category: cupcake
    flavor: vanilla
    rests_on: plate-1
    position: [-0.25, 0.37, 0.04]
  - id: cupcake-3
    category: cupcake
    flavor: vanilla
    rests_on: plate-1
    position: [-0.19, 0.37, 0.04]
  - id: cupcake-4
    category: cupcake
    flavor: vanilla
    rests_on: plate-1
    position: [-0.31, 0.43, 0.04]
  - id: cupcake-5
    category: cupcake
    flavor: vanilla
    rests_on: plate-1
    position: [-0.25, 0.43, 0.04]
  - id: cupcake-6
    category: cupcake
    flavor: vanilla
    rests_on: plate-1
    position: [-0.19, 0.43, 0.04]
  - id: cupcake-7
    category: cupcake
    flavor: chocolate
    rests_on: plate-2
    position: [0.19, 0.37, 0.04]
  - id: cupcake-8
    category: cupcake
    flavor: chocolate
    rests_on: plate-2
    position: [0.25, 0.37, 0.04]
  - id: cupcake-9
    category: cupcake
    flavor: chocolate
    rests_on: plate-2
    position: [0.31, 0.37, 0.04]
  - id: cupcake-10
    category: cupcake
    flavor: chocolate
    rests_on: plate-2
    position: [0.19, 0.43, 0.04]
  - id: cupcake-11
    category: cupcake
    flavor: chocolate
    rests_on: plate-2
    position: [0.25, 0.43, 0.04]
  - id: cupcake-12
    category: cupcake
    flavor: chocolate
    rests_on: plate-2
    position: [0.31, 0.43, 0.04]
  - id: jug-1
    category: jug
    contents: lemonade
    position: [0.0, 0.7, 0.12]
  - id: hat-1
    category: party hat
    position: [-0.2, 0.15, 0.07]
  - id: hat-2
    category: party hat
    position: [0.0, 0.15, 0.07]
  - id: hat-3
    category: party hat
    position: [0.2, 0.15, 0.07]
  - id: scissors-1
    category: scissors
    position: [0.5, 0.2, 0.005]
  - id: balloon-1
    category: balloon
    state: not blown up
    position: [-0.5, 0.2, 0.003]
  - id: balloon-2
    category: balloon
    state: not blown up
    position: [-0.47, 0.25, 0.003]
