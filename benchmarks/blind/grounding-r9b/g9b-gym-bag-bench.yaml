name: g9b-gym-bag-bench
batch: "grounding-r9b"
description: >
  A bench in a gym locker room. There is a bottle of blue Gatorade, a reusable
  steel bottle of water, a can of Monster energy drink, and a protein shaker with
  chocolate protein shake in it. A Clif bar and a banana lie beside a rolled-up
  towel. A stick of Degree deodorant, a padlock, a pair of earbuds, and a sweaty
  T-shirt are at the end.
requests:
  - text: something to drink after my workout, not the energy drink
    kind: negation
    targets: [bottle-1, bottle-2, shaker-1]
  - text: that shaker, it needs rinsing before it stinks
    kind: reference
    targets: [shaker-1]
  - text: something with electrolytes
    kind: property
    targets: [bottle-1]
  - text: a towel please, I'm dripping
    kind: category
    targets: [towel-1]
  - text: is there anything with caffeine I can have before I lift
    kind: property
    targets: [can-1]
  - text: I need some food, the bar or the banana
    kind: alternative
    targets: [bar-1, banana-1]
  - text: any shampoo in there
    kind: category
    targets: []
    why: there's deodorant but no shampoo
objects:
  - {id: bottle-1, category: bottle, brand: gatorade, contents: sports drink, color: blue, position: [-0.40, 0.20, 0.10]}
  - {id: bottle-2, category: water bottle, material: steel, contents: water, position: [-0.30, 0.20, 0.12]}
  - {id: can-1, category: can, brand: monster, contents: energy drink, position: [-0.20, 0.20, 0.07]}
  - {id: shaker-1, category: shaker bottle, contents: protein shake, flavor: chocolate, position: [-0.10, 0.20, 0.10]}
  - {id: bar-1, category: energy bar, brand: clif, position: [0.00, 0.10, 0.01]}
  - {id: banana-1, category: banana, position: [0.08, 0.10, 0.02]}
  - {id: towel-1, category: towel, state: rolled, position: [0.20, 0.15, 0.05]}
  - {id: deodorant-1, category: deodorant, brand: degree, position: [0.30, 0.25, 0.06]}
  - {id: padlock-1, category: padlock, position: [0.38, 0.10, 0.02]}
  - {id: earbuds-1, category: earbuds, position: [0.45, 0.20, 0.01]}
  - {id: shirt-1, category: t-shirt, state: sweaty, position: [0.50, 0.10, 0.02]}
