name: g10b-coffee-station
batch: "grounding-r10b"
description: >
  An office coffee station with a Keurig coffee maker, a box of Starbucks
  coffee pods, an empty white mug, a green mug of hot tea, a carton of Oatly
  oat milk, a sugar bowl, two Splenda packets, a metal spoon, a wooden
  stirrer, a blueberry muffin, a glazed donut, a stack of napkins and a kettle
  of just-boiled water.
requests:
  - text: "Grab me a pastry?"
    kind: category
    targets: [muffin-1, donut-1]
  - text: "Something to sweeten my tea that isn't sugar."
    kind: combined
    targets: [packet-1, packet-2]
    why: the Splenda packets are the non-sugar sweetener.
  - text: "What can I stir this with?"
    kind: use
    targets: [spoon-1, stirrer-1]
  - text: "Sugar or sweetener, whichever's handy."
    kind: alternative
    targets: [bowl-1, packet-1, packet-2]
  - text: "Something dairy-free to lighten my coffee."
    kind: property
    targets: [carton-1]
  - text: "That mug nobody's using — can I grab it?"
    kind: reference
    targets: [mug-1]
    why: the empty mug is the unused one.
  - text: "Something to eat that's not the donut."
    kind: negation
    targets: [muffin-1]
  - text: "Do we have any Nescafé?"
    kind: brand
    targets: []
    why: the coffee pods are Starbucks; there is no Nescafé.
objects:
  - id: maker-1
    category: coffee maker
    brand: keurig
    position: [-0.40, 0.50, 0.18]
  - id: box-1
    category: box
    brand: starbucks
    contents: coffee pods
    position: [-0.20, 0.50, 0.06]
  - id: mug-1
    category: mug
    color: white
    state: empty
    position: [-0.10, 0.20, 0.05]
  - id: mug-2
    category: mug
    color: green
    contents: tea
    state: hot
    position: [0.05, 0.15, 0.05]
  - id: carton-1
    category: carton
    brand: oatly
    contents: oat milk
    position: [0.20, 0.45, 0.12]
  - id: bowl-1
    category: sugar bowl
    contents: sugar
    position: [0.15, 0.30, 0.04]
  - id: packet-1
    category: packet
    brand: splenda
    contents: sweetener
    position: [0.25, 0.20, 0.003]
  - id: packet-2
    category: packet
    brand: splenda
    contents: sweetener
    position: [0.28, 0.21, 0.003]
  - id: spoon-1
    category: spoon
    material: metal
    position: [0.10, 0.05, 0.005]
  - id: stirrer-1
    category: stirrer
    material: wood
    position: [0.15, 0.05, 0.003]
  - id: muffin-1
    category: muffin
    flavor: blueberry
    position: [0.40, 0.15, 0.04]
  - id: donut-1
    category: donut
    kind: glazed
    position: [0.50, 0.18, 0.02]
  - id: napkins-1
    category: napkins
    position: [0.45, 0.40, 0.02]
  - id: kettle-1
    category: kettle
    contents: water
    state: hot
    position: [-0.45, 0.20, 0.12]
