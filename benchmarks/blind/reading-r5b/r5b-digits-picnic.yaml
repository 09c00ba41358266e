name: r5b-digits-picnic
batch: "reading-r5b"
style: "digits"
description: >
  Picnic blanket: half a dozen devilled eggs on a tray, 2 bottles of lemonade,
  a pair of paper plates, 3 forks, a couple of apples and 1 thermos of coffee.
requests:
  - text: an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6]
  - text: lemonade please
    targets: [bottle-1, bottle-2]
  - text: pass a fork
    targets: [fork-1, fork-2, fork-3]
  - text: one of the apples
    targets: [apple-1, apple-2]
  - text: the thermos
    targets: [thermos-1]
  - text: a plate
    targets: [plate-1, plate-2]
objects:
  - {id: tray-1, category: tray, position: [0.00, 0.50, 0.01]}
  - {id: egg-1, category: egg, position: [-0.08, 0.46, 0.03], rests_on: tray-1, kind: devilled}
  - {id: egg-2, category: egg, position: [0.00, 0.46, 0.03], rests_on: tray-1, kind: devilled}
  - {id: egg-3, category: egg, position: [0.08, 0.46, 0.03], rests_on: tray-1, kind: devilled}
  - {id: egg-4, category: egg, position: [-0.08, 0.54, 0.03], rests_on: tray-1, kind: devilled}
  - {id: egg-5, category: egg, position: [0.00, 0.54, 0.03], rests_on: tray-1, kind: devilled}
  - {id: egg-6, category: egg, position: [0.08, 0.54, 0.03], rests_on: tray-1, kind: devilled}
  - {id: bottle-1, category: bottle, position: [0.40, 0.60, 0.12], contents: lemonade}
  - {id: bottle-2, category: bottle, position: [0.47, 0.60, 0.12], contents: lemonade}
  - {id: plate-1, category: plate, position: [-0.30, 0.20, 0.01], material: paper}
  - {id: plate-2, category: plate, position: [0.30, 0.20, 0.01], material: paper}
  - {id: fork-1, category: fork, position: [-0.40, 0.20, 0.01]}
  - {id: fork-2, category: fork, position: [0.40, 0.20, 0.01]}
  - {id: fork-3, category: fork, position: [0.00, 0.25, 0.01]}
  - {id: apple-1, category: apple, position: [-0.45, 0.55, 0.04]}
  - {id: apple-2, category: apple, position: [-0.38, 0.58, 0.04]}
  - {id: thermos-1, category: thermos, position: [0.20, 0.70, 0.14], contents: coffee}
