name: r11b-typos-workbench
batch: "reading-r11b"
style: "typos"
description: >
  On the bench theres a hammmer, a box of nials, a screwdirver with a yelow handle and a
  smaller one with a red hanlde. Theres also a tin of blue paint (lid is on so dont worry),
  a sheet of sandpapper, a sprit level along the back edge, and my saftey goggles.
requests:
  - text: a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: the smaller screwdriver
    targets: [screwdriver-2]
  - text: the paint
    targets: [tin-1]
  - text: the nails
    targets: [box-1]
  - text: my goggles
    targets: [goggles-1]
  - text: the screwdriver with the yellow handle
    targets: [screwdriver-1]
objects:
  - {id: hammer-1, category: hammer, position: [-0.4, 0.25, 0.02]}
  - {id: box-1, category: box, position: [-0.2, 0.3, 0.03], contents: nails}
  - {id: screwdriver-1, category: screwdriver, position: [0.0, 0.15, 0.015], handle: yellow, size: 2}
  - {id: screwdriver-2, category: screwdriver, position: [0.08, 0.15, 0.012], handle: red, size: 1}
  - {id: tin-1, category: tin, position: [0.35, 0.35, 0.06], contents: blue paint, lid: "on"}
  - {id: sandpaper-1, category: sandpaper, position: [0.2, 0.2, 0.001]}
  - {id: level-1, category: spirit level, position: [0.0, 0.6, 0.03]}
  - {id: goggles-1, category: safety goggles, position: [-0.35, 0.1, 0.03]}
