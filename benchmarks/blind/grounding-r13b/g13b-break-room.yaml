name: g13b-break-room
batch: "grounding-r13b"
description: >
  A break-room counter holds a bag of Starbucks ground coffee, a box of Lipton
  tea bags, a jar of honey, a carton of half-and-half, a sugar bowl full of
  sugar, a box of Splenda packets, a clean empty white mug, a red mug of hot
  coffee, a chipped, dirty mug with a spoon still in it, a plate with two
  glazed donuts, and a roll of paper towels.
requests:
  - text: "I want something sweet."
    kind: property
    targets: [jar-1, bowl-1, box-2, donut-1, donut-2]
    why: "Honey, sugar, Splenda and the donuts are all sweet."
  - text: "I've been yawning all morning."
    kind: need
    targets: [mug-2, bag-1, box-1]
    why: "Anything with caffeine helps; the coffee is ready, the grounds and tea bags can be brewed."
  - text: "That mug is gross, hand it over so I can wash it."
    kind: reference
    targets: [mug-3]
    why: "The chipped mug is the dirty one."
  - text: "Where'd the Lipton go?"
    kind: brand
    targets: [box-1]
  - text: "A sweetener, but not actual sugar."
    kind: negation
    targets: [box-2]
    why: "Honey is itself a sugar; Splenda is the sugar substitute."
  - text: "Milk or cream for my coffee?"
    kind: alternative
    targets: [carton-1]
    why: "Half-and-half is part milk, part cream."
  - text: "A clean mug with nothing in it."
    kind: combined
    targets: [mug-1]
  - text: "Something to wipe up this spill."
    kind: use
    targets: [towels-1]
objects:
  - id: bag-1
    category: bag
    brand: starbucks
    contents: ground coffee
    position: [-0.50, 0.45, 0.10]
  - id: box-1
    category: box
    brand: lipton
    contents: tea bags
    position: [-0.38, 0.45, 0.06]
  - id: jar-1
    category: jar
    contents: honey
    position: [-0.28, 0.35, 0.06]
  - id: carton-1
    category: carton
    contents: half-and-half
    position: [-0.18, 0.40, 0.08]
  - id: bowl-1
    category: sugar bowl
    contents: sugar
    position: [-0.08, 0.30, 0.04]
  - id: box-2
    category: box
    brand: splenda
    contents: sweetener packets
    position: [0.02, 0.35, 0.04]
  - id: mug-1
    category: mug
    color: white
    state: empty
    cleanliness: clean
    position: [0.12, 0.15, 0.05]
  - id: mug-2
    category: mug
    color: red
    contents: coffee
    state: hot
    position: [0.22, 0.15, 0.05]
  - id: mug-3
    category: mug
    cleanliness: dirty
    condition: chipped
    position: [0.32, 0.20, 0.05]
  - id: spoon-1
    category: spoon
    position: [0.32, 0.20, 0.08]
    in: mug-3
  - id: plate-1
    category: plate
    position: [0.45, 0.35, 0.01]
  - id: donut-1
    category: donut
    kind: glazed
    position: [0.43, 0.35, 0.03]
    rests_on: plate-1
  - id: donut-2
    category: donut
    kind: glazed
    position: [0.47, 0.35, 0.03]
    rests_on: plate-1
  - id: towels-1
    category: paper towels
    position: [0.58, 0.45, 0.12]
