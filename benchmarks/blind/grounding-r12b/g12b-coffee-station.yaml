name: g12b-coffee-station
batch: "grounding-r12b"
description: >
  The break-room counter at work. There's a Keurig machine with a box of K-cups
  next to it, a carton of oat milk, a jar of sugar cubes, a bowl of Splenda
  packets, a stack of paper cups, a box of Lipton tea bags, a plate of donuts, a
  box of wooden stirrers and a bottle of hand sanitizer. There are two mugs: a
  dirty one printed "World's Best Boss" and a clean plain white one.
requests:
  - text: a sweetener with zero calories
    kind: combined
    targets: [bowl-1]
  - text: grab that boss mug, someone left it crusty again - I'll wash it
    kind: reference
    targets: [mug-1]
  - text: I'll take a mug, just not the dirty one
    kind: negation
    targets: [mug-2]
  - text: where's the Lipton?
    kind: brand
    targets: [box-2]
  - text: I like my coffee white but dairy wrecks my stomach
    kind: need
    targets: [carton-1]
  - text: what can I stir my tea with?
    kind: use
    targets: [box-3]
  - text: a donut or a sugar cube, I just need a sugar hit
    kind: alternative
    targets: [plate-1, jar-1]
objects:
  - {id: machine-1, category: coffee maker, brand: keurig, position: [-0.50, 0.45, 0.18]}
  - {id: box-1, category: box, contents: k-cups, position: [-0.32, 0.45, 0.06]}
  - {id: carton-1, category: carton, contents: oat milk, position: [-0.20, 0.40, 0.11]}
  - {id: jar-1, category: jar, contents: sugar cubes, position: [-0.08, 0.38, 0.06]}
  - {id: bowl-1, category: bowl, brand: splenda, contents: sweetener packets, position: [0.02, 0.35, 0.03]}
  - {id: cups-1, category: paper cup, state: stack, position: [0.15, 0.45, 0.10]}
  - {id: box-2, category: box, brand: lipton, contents: tea bags, position: [0.26, 0.42, 0.05]}
  - {id: plate-1, category: plate, contents: donuts, position: [0.40, 0.30, 0.03]}
  - {id: box-3, category: box, contents: stirrers, material: wood, position: [0.10, 0.30, 0.03]}
  - {id: bottle-1, category: hand sanitizer, position: [0.55, 0.45, 0.08]}
  - {id: mug-1, category: mug, print: "World's Best Boss", state: dirty, position: [-0.25, 0.15, 0.05]}
  - {id: mug-2, category: mug, color: white, state: clean, position: [0.20, 0.15, 0.05]}
