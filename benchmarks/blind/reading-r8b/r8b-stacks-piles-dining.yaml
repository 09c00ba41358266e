name: r8b-stacks-piles-dining
batch: "reading-r8b"
style: "stacks-piles"
description: >
  The dinner dishes have been stacked up on the dining table but not carried
  out yet. At the near end there's a pile of four dinner plates, all white
  except the one right at the bottom, which is the blue one from the old set.
  Somebody has dumped two forks and a knife on top of that pile. Further back
  is a tower of three bowls, each a bit smaller than the one under it, and
  the top bowl still has some rice in it. Next to the bowls are two place mats
  stacked on each other with the salt shaker sitting on them.
requests:
  - text: the blue plate
    targets: [plate-1]
  - text: a white plate
    targets: [plate-2, plate-3, plate-4]
  - text: the biggest bowl
    targets: [bowl-1]
  - text: a fork
    targets: [fork-1, fork-2]
  - text: the bowl with rice
    targets: [bowl-3]
  - text: one of the place mats
    targets: [mat-1, mat-2]
  - text: the salt
    targets: [shaker-1]
objects:
  - id: plate-1
    category: plate
    color: blue
    kind: dinner plate
    position: [0.0, 0.2, 0.006]
  - id: plate-2
    category: plate
    color: white
    kind: dinner plate
    rests_on: plate-1
    position: [0.0, 0.2, 0.018]
  - id: plate-3
    category: plate
    color: white
    kind: dinner plate
    rests_on: plate-2
    position: [0.0, 0.2, 0.03]
  - id: plate-4
    category: plate
    color: white
    kind: dinner plate
    rests_on: plate-3
    position: [0.0, 0.2, 0.042]
  - id: fork-1
    category: fork
    rests_on: plate-4
    position: [-0.03, 0.2, 0.052]
  - id: fork-2
    category: fork
    rests_on: plate-4
    position: [0.0, 0.2, 0.052]
  - id: knife-1
    category: knife
    rests_on: plate-4
    position: [0.03, 0.2, 0.052]
  - id: bowl-1
    category: bowl
    size: 3
    position: [-0.05, 0.6, 0.035]
  - id: bowl-2
    category: bowl
    size: 2
    rests_on: bowl-1
    position: [-0.05, 0.6, 0.06]
  - id: bowl-3
    category: bowl
    size: 1
    contents: rice
    rests_on: bowl-2
    position: [-0.05, 0.6, 0.085]
  - id: mat-1
    category: place mat
    position: [0.3, 0.6, 0.003]
  - id: mat-2
    category: place mat
    rests_on: mat-1
    position: [0.3, 0.6, 0.008]
  - id: shaker-1
    category: salt shaker
    rests_on: mat-2
    position: [0.3, 0.6, 0.05]
