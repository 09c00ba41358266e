name: "r2-child-tower"
batch: "reading-r2"
style: "child"
description: "i maked a tower!! it is red then blue then red then yellow then green. green is the top. and next to the tower is the other blocks, there is two, they are blue. both of them blue. and my robot is on the other side of the tower watching it. he is silver. the tower is very tall dont nock it over."
requests:
  - text: "the top block"
    targets: ["blk-5"]
  - text: "a blue block"
    targets: ["blk-2", "blk-6", "blk-7"]
  - text: "the yellow block"
    targets: ["blk-4"]
  - text: "the robot"
    targets: ["robot-1"]
objects:
  - id: "blk-1"
    category: "block"
    position: [0.0, 0.4, 0.025]
    color: "red"
  - id: "blk-2"
    category: "block"
    position: [0.0, 0.4, 0.075]
    rests_on: "blk-1"
    color: "blue"
  - id: "blk-3"
    category: "block"
    position: [0.0, 0.4, 0.125]
    rests_on: "blk-2"
    color: "red"
  - id: "blk-4"
    category: "block"
    position: [0.0, 0.4, 0.175]
    rests_on: "blk-3"
    color: "yellow"
  - id: "blk-5"
    category: "block"
    position: [0.0, 0.4, 0.225]
    rests_on: "blk-4"
    color: "green"
  - id: "blk-6"
    category: "block"
    position: [0.12, 0.4, 0.025]
    color: "blue"
  - id: "blk-7"
    category: "block"
    position: [0.2, 0.4, 0.025]
    color: "blue"
  - id: "robot-1"
    category: "robot"
    position: [-0.2, 0.4, 0.08]
    color: "silver"
