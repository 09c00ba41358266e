name: g14b-coffee-station
batch: "grounding-r14b"
description: >
  An office coffee station with a Nespresso machine, a steaming mug of black
  coffee, a carton of oat milk, a carton of whole milk, a jar of sugar cubes, a
  box of Splenda packets, a stack of paper cups, a box of Lipton tea bags, a
  packet of Oreos, a teaspoon, and a kettle of hot water.
requests:
  - text: "Anything sweet around here?"
    kind: property
    targets: [jar-1, box-1, packet-1]
    why: "Sugar cubes, Splenda and Oreos are all sweet."
  - text: "Could you pass me an Oreo?"
    kind: brand
    targets: [packet-1]
  - text: "Is there anything I can stir my coffee with?"
    kind: use
    targets: [teaspoon-1]
  - text: "Tea or coffee, either's fine."
    kind: alternative
    targets: [mug-1, box-2]
    why: "The coffee is ready in the mug; the Lipton box holds tea."
  - text: "A sweetener that isn't sugar."
    kind: negation
    targets: [box-1]
  - text: "That coffee's mine, slide it over."
    kind: reference
    targets: [mug-1]
  - text: "Is there any cream?"
    kind: category
    targets: []
    why: "There is only oat milk and whole milk, no cream."
  - text: "Milk that isn't dairy."
    kind: combined
    targets: [carton-1]
objects:
  - id: coffee-machine-1
    category: coffee machine
    brand: nespresso
    position: [-0.45, 0.50, 0.15]
  - id: mug-1
    category: mug
    contents: black coffee
    state: hot
    position: [-0.30, 0.25, 0.05]
  - id: carton-1
    category: carton
    contents: oat milk
    position: [-0.15, 0.40, 0.10]
  - id: carton-2
    category: carton
    contents: whole milk
    position: [-0.05, 0.40, 0.10]
  - id: jar-1
    category: jar
    contents: sugar cubes
    position: [0.05, 0.30, 0.05]
  - id: box-1
    category: box
    brand: splenda
    contents: sweetener packets
    position: [0.13, 0.30, 0.04]
  - id: cups-1
    category: cup
    material: paper
    kind: stack
    position: [0.25, 0.50, 0.10]
  - id: box-2
    category: box
    brand: lipton
    contents: tea bags
    position: [0.30, 0.30, 0.04]
  - id: packet-1
    category: packet
    brand: oreo
    contents: cookies
    position: [0.40, 0.20, 0.03]
  - id: teaspoon-1
    category: spoon
    kind: teaspoon
    position: [-0.20, 0.15, 0.01]
  - id: kettle-1
    category: kettle
    contents: hot water
    position: [0.48, 0.50, 0.12]
