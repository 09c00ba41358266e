name: "r3a-containers-sewing"
style: "containers"
batch: "reading-r3a"
description: >
  My sewing things are on the dining table. I keep them in an old biscuit tin,
  and the lid is on it at the moment. Inside the tin are a pincushion, a tape
  measure and two spools of thread, one red and one white. To the right of the
  tin there's a jar of buttons, and a pair of scissors on the left.
requests:
  - text: "the red thread"
    targets: ["spool-1"]
  - text: "the tape measure"
    targets: ["tape-1"]
  - text: "the buttons"
    targets: ["jar-1"]
  - text: "scissors please"
    targets: ["scissors-1"]
  - text: "the lid of the tin"
    targets: ["lid-1"]
objects:
  - id: "tin-1"
    category: "tin"
    position: [0.000, 0.450, 0.050]
    kind: "biscuit"
  - id: "lid-1"
    category: "lid"
    position: [0.000, 0.450, 0.105]
    rests_on: "tin-1"
  - id: "pincushion-1"
    category: "pincushion"
    position: [-0.050, 0.450, 0.030]
    in: "tin-1"
  - id: "tape-1"
    category: "tape measure"
    position: [0.050, 0.420, 0.020]
    in: "tin-1"
  - id: "spool-1"
    category: "spool"
    position: [0.030, 0.490, 0.025]
    in: "tin-1"
    color: "red"
    contents: "thread"
  - id: "spool-2"
    category: "spool"
    position: [0.070, 0.490, 0.025]
    in: "tin-1"
    color: "white"
    contents: "thread"
  - id: "jar-1"
    category: "jar"
    position: [0.300, 0.450, 0.050]
    contents: "buttons"
  - id: "scissors-1"
    category: "scissors"
    position: [-0.300, 0.450, 0.010]
