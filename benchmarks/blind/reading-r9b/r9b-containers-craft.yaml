name: r9b-containers-craft
batch: "reading-r9b"
style: "containers"
description: >
  The craft table has a shoebox full of ribbon, a blue ribbon and a gold ribbon I think. A mason
  jar holds paintbrushes, maybe four of them. There's a tin of buttons with the lid on, and a
  little plastic cup of water for rinsing brushes. A sewing kit in a zipped pouch sits at the
  back; inside are a needle case and a spool of white thread.
requests:
  - text: the gold ribbon
    targets: [ribbon-2]
  - text: a paintbrush
    targets: [brush-1, brush-2, brush-3, brush-4]
  - text: the buttons
    targets: [tin-1]
  - text: the white thread
    targets: [spool-1]
  - text: the water cup
    targets: [cup-1]
  - text: the glue gun
    targets: []
objects:
  - {id: box-1, category: shoebox, position: [-0.3, 0.3, 0.06]}
  - {id: ribbon-1, category: ribbon, color: blue, in: box-1, position: [-0.32, 0.3, 0.04]}
  - {id: ribbon-2, category: ribbon, color: gold, in: box-1, position: [-0.28, 0.3, 0.04]}
  - {id: jar-1, category: mason jar, position: [0.0, 0.35, 0.07]}
  - {id: brush-1, category: paintbrush, in: jar-1, position: [-0.01, 0.35, 0.12]}
  - {id: brush-2, category: paintbrush, in: jar-1, position: [0.01, 0.35, 0.12]}
  - {id: brush-3, category: paintbrush, in: jar-1, position: [0.0, 0.34, 0.12]}
  - {id: brush-4, category: paintbrush, in: jar-1, position: [0.0, 0.36, 0.12]}
  - {id: tin-1, category: tin, contents: buttons, position: [0.25, 0.2, 0.03]}
  - {id: lid-1, category: lid, rests_on: tin-1, position: [0.25, 0.2, 0.065]}
  - {id: cup-1, category: cup, material: plastic, contents: water, position: [0.1, 0.1, 0.04]}
  - {id: pouch-1, category: pouch, state: zipped, contents: sewing kit, position: [0.2, 0.55, 0.03]}
  - {id: needle-1, category: needle case, in: pouch-1, position: [0.18, 0.55, 0.02]}
  - {id: spool-1, category: spool, contents: white thread, color: white, in: pouch-1, position: [0.22, 0.55, 0.02]}
