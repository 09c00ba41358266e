name: r9b-non-native-dining
batch: "reading-r9b"
style: "non-native"
description: >
  Dining table is prepared for dinner of four person. Every place have a plate white, but the
  plate of the end left is with crack. Forks is four, one for each place, knife also four. In
  middle stand a bottle of wine red and a basket with bread. Salt is there but pepper I don't
  find.
requests:
  - text: the cracked plate
    targets: [plate-1]
  - text: a plate
    targets: [plate-1, plate-2, plate-3, plate-4]
  - text: the wine
    targets: [bottle-1]
  - text: pass the pepper
    targets: []
  - text: the leftmost fork
    targets: [fork-1]
  - text: some bread
    targets: [bread-1]
objects:
  - {id: plate-1, category: plate, color: white, state: cracked, position: [-0.45, 0.15, 0.01]}
  - {id: plate-2, category: plate, color: white, position: [-0.15, 0.15, 0.01]}
  - {id: plate-3, category: plate, color: white, position: [0.15, 0.15, 0.01]}
  - {id: plate-4, category: plate, color: white, position: [0.45, 0.15, 0.01]}
  - {id: fork-1, category: fork, position: [-0.58, 0.15, 0.005]}
  - {id: fork-2, category: fork, position: [-0.28, 0.15, 0.005]}
  - {id: fork-3, category: fork, position: [0.02, 0.15, 0.005]}
  - {id: fork-4, category: fork, position: [0.32, 0.15, 0.005]}
  - {id: knife-1, category: knife, position: [-0.32, 0.15, 0.005]}
  - {id: knife-2, category: knife, position: [-0.02, 0.15, 0.005]}
  - {id: knife-3, category: knife, position: [0.28, 0.15, 0.005]}
  - {id: knife-4, category: knife, position: [0.58, 0.15, 0.005]}
  - {id: bottle-1, category: bottle, contents: red wine, position: [-0.1, 0.5, 0.15]}
  - {id: basket-1, category: basket, position: [0.1, 0.5, 0.05]}
  - {id: bread-1, category: bread, in: basket-1, position: [0.1, 0.5, 0.07]}
  - {id: salt-1, category: salt, position: [0.25, 0.5, 0.04]}
