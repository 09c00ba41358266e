name: r11b-typos-dining
batch: "reading-r11b"
style: "typos"
description: >
  dinning table after dinnr, sorry its a state. three dirty plaets stacked up on teh left,
  two wine glases, a half eaten peice of choclate cake on a saucer, a candel thats burnt
  right down, and teh salt.
requests:
  - text: grab a wine glass
    targets: [glass-1, glass-2]
  - text: the cake
    targets: [cake-1]
  - text: the saucer
    targets: [saucer-1]
  - text: the plate on top
    targets: [plate-3]
  - text: the candle
    targets: [candle-1]
  - text: a plate
    targets: [plate-1, plate-2, plate-3]
objects:
  - {id: plate-1, category: plate, position: [-0.4, 0.35, 0.01], state: dirty}
  - {id: plate-2, category: plate, position: [-0.4, 0.35, 0.025], rests_on: plate-1, state: dirty}
  - {id: plate-3, category: plate, position: [-0.4, 0.35, 0.04], rests_on: plate-2, state: dirty}
  - {id: glass-1, category: wine glass, position: [0.0, 0.4, 0.1]}
  - {id: glass-2, category: wine glass, position: [0.1, 0.42, 0.1]}
  - {id: saucer-1, category: saucer, position: [0.3, 0.2, 0.01]}
  - {id: cake-1, category: cake, position: [0.3, 0.2, 0.04], rests_on: saucer-1, flavor: chocolate, state: half eaten}
  - {id: candle-1, category: candle, position: [0.0, 0.6, 0.03], state: burnt down}
  - {id: salt-1, category: salt shaker, position: [0.35, 0.5, 0.04]}
