name: r5b-non-native-shop-counter
batch: "reading-r5b"
style: "non-native"
description: >
  At counter of my shop there is the cash box, from metal, and behind of it the
  card machine. Left side have a jar with lollipops for the childrens and a bowl
  of keys what customers forget. One black umbrella is lying on front,
  somebody forget him today. Also two receipt roll, new ones.
requests:
  - text: the umbrella
    targets: [umbrella-1]
  - text: a receipt roll
    targets: [roll-1, roll-2]
  - text: the lollipop jar
    targets: [jar-1]
  - text: can you pass the card machine
    targets: [machine-1]
  - text: the bowl with the keys
    targets: [bowl-1]
objects:
  - {id: cashbox-1, category: cash box, position: [0.10, 0.25, 0.05], material: metal}
  - {id: machine-1, category: card machine, position: [0.10, 0.45, 0.03]}
  - {id: jar-1, category: jar, position: [-0.40, 0.35, 0.08], contents: lollipops}
  - {id: bowl-1, category: bowl, position: [-0.30, 0.20, 0.04], contents: keys}
  - {id: umbrella-1, category: umbrella, position: [0.00, 0.06, 0.03], color: black}
  - {id: roll-1, category: receipt roll, position: [0.35, 0.30, 0.03], state: new}
  - {id: roll-2, category: receipt roll, position: [0.40, 0.30, 0.03], state: new}
