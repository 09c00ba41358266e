name: r11b-rows-grids-sweetshop
batch: "reading-r11b"
style: "rows-grids"
description: >
  Along the back of the shop counter is a row of five sweet jars. Left to right: humbugs,
  lemon drops, lemon drops, cola bottles, fudge. The middle jar has lost its lid. In front of
  them sits a velvet tray of rings in two rows, four gold rings in the back row and three
  silver ones in the front row, and the last silver one on the right has a green stone. The
  till is at the right-hand end.
requests:
  - text: the lemon drops
    targets: [jar-2, jar-3]
  - text: the jar with no lid
    targets: [jar-3]
  - text: a gold ring
    targets: [ring-1, ring-2, ring-3, ring-4]
  - text: the ring with the green stone
    targets: [ring-7]
  - text: the second jar from the right
    targets: [jar-4]
  - text: a silver ring without a stone
    targets: [ring-5, ring-6]
  - text: the fudge jar
    targets: [jar-5]
objects:
  - {id: jar-1, category: jar, position: [-0.4, 0.45, 0.12], contents: humbugs}
  - {id: jar-2, category: jar, position: [-0.2, 0.45, 0.12], contents: lemon drops}
  - {id: jar-3, category: jar, position: [0.0, 0.45, 0.12], contents: lemon drops, state: no lid}
  - {id: jar-4, category: jar, position: [0.2, 0.45, 0.12], contents: cola bottles}
  - {id: jar-5, category: jar, position: [0.4, 0.45, 0.12], contents: fudge}
  - {id: tray-1, category: tray, position: [0.0, 0.2, 0.01], material: velvet}
  - {id: ring-1, category: ring, position: [-0.09, 0.23, 0.02], in: tray-1, color: gold}
  - {id: ring-2, category: ring, position: [-0.03, 0.23, 0.02], in: tray-1, color: gold}
  - {id: ring-3, category: ring, position: [0.03, 0.23, 0.02], in: tray-1, color: gold}
  - {id: ring-4, category: ring, position: [0.09, 0.23, 0.02], in: tray-1, color: gold}
  - {id: ring-5, category: ring, position: [-0.06, 0.17, 0.02], in: tray-1, color: silver}
  - {id: ring-6, category: ring, position: [0.0, 0.17, 0.02], in: tray-1, color: silver}
  - {id: ring-7, category: ring, position: [0.06, 0.17, 0.02], in: tray-1, color: silver, stone: green}
  - {id: till-1, category: till, position: [0.7, 0.35, 0.1]}
