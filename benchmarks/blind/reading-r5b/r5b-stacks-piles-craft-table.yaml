name: r5b-stacks-piles-craft-table
batch: "reading-r5b"
style: "stacks-piles"
description: >
  The felt squares on the craft table are in one pile: green on the bottom,
  then two pink ones, then an orange one on top. Beside that pile is a little
  tower of four wooden thread spools, the bottom two wound with white thread and
  the top two with black, and a pincushion perched on the very top. The glue
  gun is lying on its side in front of everything, with a roll of ribbon
  balanced on it.
requests:
  - text: a pink felt square
    targets: [felt-2, felt-3]
  - text: the green felt
    targets: [felt-1]
  - text: a spool of black thread
    targets: [spool-3, spool-4]
  - text: the bottom spool
    targets: [spool-1]
  - text: the glue gun
    targets: [gluegun-1]
  - text: the pincushion
    targets: [pincushion-1]
  - text: white thread
    targets: [spool-1, spool-2]
objects:
  - {id: felt-1, category: felt square, position: [-0.20, 0.35, 0.002], color: green}
  - {id: felt-2, category: felt square, position: [-0.20, 0.35, 0.005], rests_on: felt-1, color: pink}
  - {id: felt-3, category: felt square, position: [-0.20, 0.35, 0.008], rests_on: felt-2, color: pink}
  - {id: felt-4, category: felt square, position: [-0.20, 0.35, 0.011], rests_on: felt-3, color: orange}
  - {id: spool-1, category: spool, position: [0.05, 0.35, 0.02], material: wood, thread: white}
  - {id: spool-2, category: spool, position: [0.05, 0.35, 0.06], rests_on: spool-1, material: wood, thread: white}
  - {id: spool-3, category: spool, position: [0.05, 0.35, 0.10], rests_on: spool-2, material: wood, thread: black}
  - {id: spool-4, category: spool, position: [0.05, 0.35, 0.14], rests_on: spool-3, material: wood, thread: black}
  - {id: pincushion-1, category: pincushion, position: [0.05, 0.35, 0.18], rests_on: spool-4}
  - {id: gluegun-1, category: glue gun, position: [-0.05, 0.12, 0.03]}
  - {id: ribbon-1, category: ribbon, position: [-0.05, 0.12, 0.08], rests_on: gluegun-1}
