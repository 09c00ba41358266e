name: r5b-operator-notes-workbench
batch: "reading-r5b"
style: "operator-notes"
description: >
  Workbench, surface otherwise clear. (1) Claw hammer, front edge, just left of
  centre, head facing away. (2) Two flathead screwdrivers side by side, right of
  the hammer: left one yellow handle, right one black handle. (3) Tape measure,
  back left corner. (4) Jar of wood screws, back centre, lid on. (5) Three
  sheets of sandpaper stacked front right, with the block plane sitting on top
  of the stack. (6) Safety goggles, back right.
requests:
  - text: a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: the one with the yellow handle
    targets: [screwdriver-1]
  - text: a sheet of sandpaper
    targets: [sandpaper-1, sandpaper-2, sandpaper-3]
  - text: the bottom sheet of sandpaper
    targets: [sandpaper-1]
  - text: tape measure
    targets: [tape-measure-1]
  - text: hand me the plane
    targets: [plane-1]
objects:
  - {id: hammer-1, category: hammer, position: [-0.10, 0.08, 0.02], kind: claw}
  - {id: screwdriver-1, category: screwdriver, position: [0.05, 0.10, 0.01], kind: flathead, handle: yellow}
  - {id: screwdriver-2, category: screwdriver, position: [0.10, 0.10, 0.01], kind: flathead, handle: black}
  - {id: tape-measure-1, category: tape measure, position: [-0.45, 0.50, 0.03]}
  - {id: jar-1, category: jar, position: [0.00, 0.50, 0.06], contents: wood screws, lid: "on"}
  - {id: sandpaper-1, category: sandpaper, position: [0.40, 0.12, 0.001]}
  - {id: sandpaper-2, category: sandpaper, position: [0.40, 0.12, 0.002], rests_on: sandpaper-1}
  - {id: sandpaper-3, category: sandpaper, position: [0.40, 0.12, 0.003], rests_on: sandpaper-2}
  - {id: plane-1, category: plane, position: [0.40, 0.12, 0.04], rests_on: sandpaper-3, kind: block}
  - {id: goggles-1, category: safety goggles, position: [0.45, 0.50, 0.03]}
