name: r7b-rows-grids-muffins
batch: "reading-r7b"
style: "rows-grids"
description: >
  On the bakery counter there's a baking tray with twelve muffins in three
  rows of four. The back row is blueberry, the middle row chocolate and the
  front row plain. The second muffin from the left in the front row is burnt.
  To the right of the tray stand three jars in a line: jam, jam, honey.
requests:
  - text: a blueberry muffin
    targets: [muffin-b1, muffin-b2, muffin-b3, muffin-b4]
  - text: the burnt one
    targets: [muffin-f2]
  - text: a chocolate muffin
    targets: [muffin-m1, muffin-m2, muffin-m3, muffin-m4]
  - text: the honey
    targets: [jar-3]
  - text: a jar of jam
    targets: [jar-1, jar-2]
  - text: the front left muffin
    targets: [muffin-f1]
objects:
  - id: tray-1
    category: baking tray
    position: [-0.20, 0.40, 0.01]
  - id: muffin-f1
    category: muffin
    position: [-0.35, 0.32, 0.05]
    rests_on: tray-1
    flavor: plain
  - id: muffin-f2
    category: muffin
    position: [-0.25, 0.32, 0.05]
    rests_on: tray-1
    flavor: plain
    state: burnt
  - id: muffin-f3
    category: muffin
    position: [-0.15, 0.32, 0.05]
    rests_on: tray-1
    flavor: plain
  - id: muffin-f4
    category: muffin
    position: [-0.05, 0.32, 0.05]
    rests_on: tray-1
    flavor: plain
  - id: muffin-m1
    category: muffin
    position: [-0.35, 0.40, 0.05]
    rests_on: tray-1
    flavor: chocolate
  - id: muffin-m2
    category: muffin
    position: [-0.25, 0.40, 0.05]
    rests_on: tray-1
    flavor: chocolate
  - id: muffin-m3
    category: muffin
    position: [-0.15, 0.40, 0.05]
    rests_on: tray-1
    flavor: chocolate
  - id: muffin-m4
    category: muffin
    position: [-0.05, 0.40, 0.05]
    rests_on: tray-1
    flavor: chocolate
  - id: muffin-b1
    category: muffin
    position: [-0.35, 0.48, 0.05]
    rests_on: tray-1
    flavor: blueberry
  - id: muffin-b2
    category: muffin
    position: [-0.25, 0.48, 0.05]
    rests_on: tray-1
    flavor: blueberry
  - id: muffin-b3
    category: muffin
    position: [-0.15, 0.48, 0.05]
    rests_on: tray-1
    flavor: blueberry
  - id: muffin-b4
    category: muffin
    position: [-0.05, 0.48, 0.05]
    rests_on: tray-1
    flavor: blueberry
  - id: jar-1
    category: jar
    position: [0.15, 0.40, 0.06]
    contents: jam
  - id: jar-2
    category: jar
    position: [0.25, 0.40, 0.06]
    contents: jam
  - id: jar-3
    category: jar
    position: [0.35, 0.40, 0.06]
    contents: honey
