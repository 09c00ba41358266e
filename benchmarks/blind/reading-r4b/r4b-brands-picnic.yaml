name: r4b-brands-picnic
batch: "reading-r4b"
style: "brands"
description: >
  Out on the picnic blanket by the lake we've got two bottles of San Pellegrino, a
  bag of Doritos (Cool Original), a tube of Pringles, sour cream and onion, a box of
  Jaffa Cakes, Dad's Thermos of tea, a jar of Nutella and a packet of Hobnobs that's
  already been opened. Someone also brought the Frisbee.
requests:
  - text: pass the crisps
    targets: [bag-1, tube-1]
  - text: a San Pellegrino
    targets: [bottle-1, bottle-2]
  - text: the Nutella
    targets: [jar-1]
  - text: some tea
    targets: [flask-1]
  - text: the Hobnobs
    targets: [packet-1]
  - text: the Jaffa Cakes
    targets: [box-1]
objects:
  - {id: bottle-1, category: bottle, brand: san pellegrino, position: [-0.45, 0.60, 0.12]}
  - {id: bottle-2, category: bottle, brand: san pellegrino, position: [-0.38, 0.62, 0.12]}
  - {id: bag-1, category: bag, brand: doritos, flavor: cool original, position: [-0.15, 0.35, 0.03]}
  - {id: tube-1, category: tube, brand: pringles, flavor: sour cream and onion, position: [0.05, 0.40, 0.04]}
  - {id: box-1, category: box, brand: jaffa cakes, position: [0.25, 0.30, 0.02]}
  - {id: flask-1, category: flask, brand: thermos, contents: tea, owner: dad, position: [0.45, 0.65, 0.14]}
  - {id: jar-1, category: jar, brand: nutella, position: [0.20, 0.55, 0.05]}
  - {id: packet-1, category: packet, brand: hobnobs, state: opened, position: [-0.05, 0.60, 0.02]}
  - {id: frisbee-1, category: frisbee, position: [0.40, 0.15, 0.01]}
