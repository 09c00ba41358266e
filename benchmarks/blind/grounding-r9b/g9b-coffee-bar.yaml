name: g9b-coffee-bar
batch: "grounding-r9b"
description: >
  A coffee station in a break room. There is a carafe of hot regular coffee and
  a carafe of decaf, a box of Lipton black tea bags, and a tin of peppermint tea.
  A pint of Coffee-mate hazelnut creamer, a jar of sugar cubes, and some packets
  of Splenda sit next to a stack of paper cups. A red mug, a blue mug with a
  chipped rim, and a box of stir sticks are at the end.
requests:
  - text: the decaf, please, it's way too late for the real stuff
    kind: combined
    targets: [carafe-2]
  - text: is that the Lipton? I'll take a bag of it
    kind: brand
    targets: [box-1]
  - text: a tea that doesn't have caffeine
    kind: combined
    targets: [tin-1]
  - text: any mug that isn't chipped, that rim is gross
    kind: negation
    targets: [mug-1]
  - text: anything with hazelnut in it
    kind: property
    targets: [carton-1]
  - text: hand me a cup, paper or a mug, doesn't matter
    kind: alternative
    targets: [cups-1, mug-1, mug-2]
  - text: something to stir my coffee with
    kind: use
    targets: [box-2]
objects:
  - {id: carafe-1, category: carafe, contents: coffee, state: hot, position: [-0.40, 0.35, 0.15]}
  - {id: carafe-2, category: carafe, contents: decaf coffee, position: [-0.25, 0.35, 0.15]}
  - {id: box-1, category: box, brand: lipton, contents: black tea bags, position: [-0.10, 0.40, 0.06]}
  - {id: tin-1, category: tin, contents: peppermint tea, position: [0.00, 0.40, 0.06]}
  - {id: carton-1, category: creamer, brand: coffee-mate, flavor: hazelnut, position: [0.10, 0.20, 0.08]}
  - {id: jar-1, category: jar, contents: sugar cubes, position: [0.20, 0.20, 0.06]}
  - {id: packets-1, category: sweetener packets, brand: splenda, position: [0.28, 0.18, 0.01]}
  - {id: cups-1, category: paper cup, position: [0.35, 0.35, 0.10]}
  - {id: mug-1, category: mug, color: red, position: [0.40, 0.15, 0.05]}
  - {id: mug-2, category: mug, color: blue, state: chipped, position: [0.48, 0.15, 0.05]}
  - {id: box-2, category: box, contents: stir sticks, position: [0.50, 0.30, 0.05]}
