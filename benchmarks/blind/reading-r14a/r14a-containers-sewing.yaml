name: r14a-containers-sewing
batch: "reading-r14a"
style: "containers"
description: >
  My sewing things are on the craft table. The old cookie tin (lid's off,
  it's on the floor somewhere) has a smaller plastic tub inside it, and in
  that tub are three spools of thread: red, black and white. Beside the tin
  is a glass jar of buttons. Further right there's a wicker basket with two
  balls of yarn in it, one grey and one cream, and my knitting needles are
  lying across the top of the basket. The fabric scissors are at the front.
requests:
  - text: the red thread
    targets: [spool-1]
  - text: a spool of thread
    targets: [spool-1, spool-2, spool-3]
  - text: the buttons
    targets: [jar-1]
  - text: the grey yarn
    targets: [yarn-1]
  - text: some yarn, any colour
    targets: [yarn-1, yarn-2]
  - text: knitting needles
    targets: [needles-1]
  - text: the tub
    targets: [tub-1]
objects:
  - id: tin-1
    category: tin
    position: [-0.30, 0.40, 0.05]
    kind: cookie
    age: old
    state: lid off
  - id: tub-1
    category: tub
    position: [-0.30, 0.40, 0.04]
    in: tin-1
    material: plastic
    size: small
  - id: spool-1
    category: spool
    position: [-0.32, 0.40, 0.04]
    in: tub-1
    contents: thread
    color: red
  - id: spool-2
    category: spool
    position: [-0.30, 0.40, 0.04]
    in: tub-1
    contents: thread
    color: black
  - id: spool-3
    category: spool
    position: [-0.28, 0.40, 0.04]
    in: tub-1
    contents: thread
    color: white
  - id: jar-1
    category: jar
    position: [-0.10, 0.42, 0.05]
    material: glass
    contents: buttons
  - id: basket-1
    category: basket
    position: [0.30, 0.42, 0.08]
    material: wicker
  - id: yarn-1
    category: yarn
    position: [0.27, 0.42, 0.06]
    in: basket-1
    color: grey
  - id: yarn-2
    category: yarn
    position: [0.33, 0.42, 0.06]
    in: basket-1
    color: cream
  - id: needles-1
    category: knitting needles
    position: [0.30, 0.42, 0.165]
    rests_on: basket-1
  - id: scissors-1
    category: scissors
    position: [0.0, 0.12, 0.006]
    kind: fabric
