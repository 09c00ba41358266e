name: r5a-rows-grids-music
batch: "reading-r5a"
style: "rows-grids"
description: >
  Music room table. At the front there's a row of five guitar picks, left to
  right: red, red, blue, black, white. Behind those, three harmonicas in a
  line; the middle one is in C and the two on the ends are in G. Right at the
  back is a row of four CDs in their cases, and the third one's case is
  cracked.
requests:
  - text: the blue pick
    targets: [pick-3]
  - text: a red pick
    targets: [pick-1, pick-2]
  - text: the C harmonica
    targets: [harmonica-2]
  - text: the CD with the cracked case
    targets: [cd-3]
  - text: a harmonica in G
    targets: [harmonica-1, harmonica-3]
  - text: the green pick
    targets: []
  - text: the last pick on the right
    targets: [pick-5]
objects:
  - {id: pick-1, category: guitar pick, position: [-0.20, 0.10, 0.002], color: red}
  - {id: pick-2, category: guitar pick, position: [-0.10, 0.10, 0.002], color: red}
  - {id: pick-3, category: guitar pick, position: [0.00, 0.10, 0.002], color: blue}
  - {id: pick-4, category: guitar pick, position: [0.10, 0.10, 0.002], color: black}
  - {id: pick-5, category: guitar pick, position: [0.20, 0.10, 0.002], color: white}
  - {id: harmonica-1, category: harmonica, position: [-0.20, 0.30, 0.01], key: g}
  - {id: harmonica-2, category: harmonica, position: [0.00, 0.30, 0.01], key: c}
  - {id: harmonica-3, category: harmonica, position: [0.20, 0.30, 0.01], key: g}
  - {id: cd-1, category: cd, position: [-0.30, 0.55, 0.005]}
  - {id: cd-2, category: cd, position: [-0.10, 0.55, 0.005]}
  - {id: cd-3, category: cd, position: [0.10, 0.55, 0.005], case: cracked}
  - {id: cd-4, category: cd, position: [0.30, 0.55, 0.005]}
