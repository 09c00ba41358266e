name: r13b-brands-shop
batch: "reading-r13b"
style: "brands"
description: >
  At the corner shop till there's a little heap waiting to be rung up: two bottles
  of Heinz ketchup, a jar of Nutella, a box of Cheerios with today's Daily Mirror
  folded on top of it, a packet of Walkers salt and vinegar, a Mars bar, a
  Snickers, and a tube of sour cream Pringles.
requests:
  - text: a chocolate bar
    targets: [bar-1, bar-2]
  - text: the ketchup
    targets: [bottle-1, bottle-2]
  - text: the Cheerios
    targets: [box-1]
  - text: the salt and vinegar crisps
    targets: [packet-1]
  - text: the paper
    targets: [paper-1]
  - text: the Nutella
    targets: [jar-1]
  - text: the Pringles
    targets: [tube-1]
objects:
  - id: bottle-1
    category: bottle
    position: [-0.45, 0.30, 0.10]
    brand: heinz
    contents: ketchup
  - id: bottle-2
    category: bottle
    position: [-0.38, 0.30, 0.10]
    brand: heinz
    contents: ketchup
  - id: jar-1
    category: jar
    position: [-0.25, 0.25, 0.06]
    brand: nutella
  - id: box-1
    category: box
    position: [-0.05, 0.40, 0.04]
    brand: cheerios
  - id: paper-1
    category: newspaper
    position: [-0.05, 0.40, 0.085]
    rests_on: box-1
    title: daily mirror
    state: folded
  - id: packet-1
    category: packet
    position: [0.15, 0.25, 0.03]
    brand: walkers
    flavor: salt and vinegar
  - id: bar-1
    category: chocolate bar
    position: [0.28, 0.20, 0.01]
    brand: mars
  - id: bar-2
    category: chocolate bar
    position: [0.35, 0.20, 0.01]
    brand: snickers
  - id: tube-1
    category: tube
    position: [0.45, 0.35, 0.12]
    brand: pringles
    flavor: sour cream
