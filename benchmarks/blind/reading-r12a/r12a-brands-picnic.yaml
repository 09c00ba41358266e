name: r12a-brands-picnic
batch: "reading-r12a"
style: "brands"
description: >
  The picnic table in the garden has two bottles of Heineken, a can of Pepsi,
  a bag of Cool Ranch Doritos, a jar of Nutella, a tube of sour cream and onion
  Pringles, and a Tupperware box with two sandwiches in it. Dad's Thermos of
  coffee is at the end.
requests:
  - text: a Heineken
    targets: [bottle-1, bottle-2]
  - text: pass the Pringles
    targets: [tube-1]
  - text: the Nutella
    targets: [jar-1]
  - text: a sandwich
    targets: [sandwich-1, sandwich-2]
  - text: the coffee
    targets: [flask-1]
  - text: something to drink
    targets: [bottle-1, bottle-2, can-1, flask-1]
objects:
  - id: bottle-1
    category: bottle
    position: [-0.45, 0.5, 0.12]
    brand: heineken
  - id: bottle-2
    category: bottle
    position: [-0.38, 0.52, 0.12]
    brand: heineken
  - id: can-1
    category: can
    position: [-0.25, 0.4, 0.06]
    brand: pepsi
  - id: bag-1
    category: bag
    position: [-0.05, 0.35, 0.03]
    brand: doritos
    flavor: cool ranch
  - id: jar-1
    category: jar
    position: [0.1, 0.5, 0.06]
    brand: nutella
  - id: tube-1
    category: tube
    position: [0.2, 0.3, 0.04]
    brand: pringles
    flavor: sour cream and onion
  - id: box-1
    category: box
    position: [0.35, 0.45, 0.04]
    brand: tupperware
  - id: sandwich-1
    category: sandwich
    position: [0.33, 0.45, 0.03]
    in: box-1
  - id: sandwich-2
    category: sandwich
    position: [0.37, 0.45, 0.03]
    in: box-1
  - id: flask-1
    category: flask
    position: [0.58, 0.5, 0.13]
    brand: thermos
    contents: coffee
