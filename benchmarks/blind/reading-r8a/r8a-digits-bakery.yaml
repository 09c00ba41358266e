name: r8a-digits-bakery
batch: "reading-r8a"
style: "digits"
description: >
  Bakery counter at closing time, what's left: 5 croissants on the wire tray, 2 loaves of
  sourdough, 3 muffins (2 blueberry, 1 chocolate), 1 cheesecake, a couple of paper bags and a pair
  of tongs.
requests:
  - text: a croissant please
    targets: [croissant-1, croissant-2, croissant-3, croissant-4, croissant-5]
  - text: one blueberry muffin
    targets: [muffin-1, muffin-2]
  - text: the chocolate muffin
    targets: [muffin-3]
  - text: a loaf of sourdough
    targets: [loaf-1, loaf-2]
  - text: hand me the wire tray
    targets: [tray-1]
  - text: a paper bag
    targets: [bag-1, bag-2]
objects:
  - {id: tray-1, category: tray, position: [-0.30, 0.45, 0.01], material: wire}
  - {id: croissant-1, category: croissant, position: [-0.38, 0.40, 0.04], rests_on: tray-1}
  - {id: croissant-2, category: croissant, position: [-0.30, 0.40, 0.04], rests_on: tray-1}
  - {id: croissant-3, category: croissant, position: [-0.22, 0.40, 0.04], rests_on: tray-1}
  - {id: croissant-4, category: croissant, position: [-0.34, 0.50, 0.04], rests_on: tray-1}
  - {id: croissant-5, category: croissant, position: [-0.26, 0.50, 0.04], rests_on: tray-1}
  - {id: loaf-1, category: loaf, position: [0.00, 0.55, 0.06], kind: sourdough}
  - {id: loaf-2, category: loaf, position: [0.12, 0.55, 0.06], kind: sourdough}
  - {id: muffin-1, category: muffin, position: [0.25, 0.35, 0.04], flavor: blueberry}
  - {id: muffin-2, category: muffin, position: [0.31, 0.35, 0.04], flavor: blueberry}
  - {id: muffin-3, category: muffin, position: [0.37, 0.35, 0.04], flavor: chocolate}
  - {id: cheesecake-1, category: cheesecake, position: [0.35, 0.60, 0.04]}
  - {id: bag-1, category: bag, position: [0.00, 0.15, 0.005], material: paper}
  - {id: bag-2, category: bag, position: [0.06, 0.16, 0.005], material: paper}
  - {id: tongs-1, category: tongs, position: [0.20, 0.12, 0.01]}
