name: r9b-rows-grids-lab
batch: "reading-r9b"
style: "rows-grids"
description: >
  Sample tray on the bench, 2 rows by 3 columns of small jars. The front row has blue caps, the
  back row has yellow caps. In the back row the second jar is empty; everything else is full.
  The left column is labelled control.
requests:
  - text: the empty jar
    targets: [jar-b2]
  - text: a jar with a blue cap
    targets: [jar-f1, jar-f2, jar-f3]
  - text: the control jar in the back row
    targets: [jar-b1]
  - text: a control jar
    targets: [jar-f1, jar-b1]
  - text: the front right jar
    targets: [jar-f3]
objects:
  - {id: tray-1, category: tray, position: [0.0, 0.3, 0.01]}
  - {id: jar-f1, category: jar, cap_color: blue, state: full, label: control, rests_on: tray-1, position: [-0.08, 0.25, 0.04]}
  - {id: jar-f2, category: jar, cap_color: blue, state: full, rests_on: tray-1, position: [0.0, 0.25, 0.04]}
  - {id: jar-f3, category: jar, cap_color: blue, state: full, rests_on: tray-1, position: [0.08, 0.25, 0.04]}
  - {id: jar-b1, category: jar, cap_color: yellow, state: full, label: control, rests_on: tray-1, position: [-0.08, 0.35, 0.04]}
  - {id: jar-b2, category: jar, cap_color: yellow, state: empty, rests_on: tray-1, position: [0.0, 0.35, 0.04]}
  - {id: jar-b3, category: jar, cap_color: yellow, state: full, rests_on: tray-1, position: [0.08, 0.35, 0.04]}
