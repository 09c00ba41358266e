name: g9b-kitchen-counter
batch: "grounding-r9b"
description: >
  A kitchen counter. On the left are a chilled can of Coca-Cola and a can of
  Pepsi, next to a cold bottle of water. In the middle sits a white mug of hot
  coffee. A red apple and a banana lie near a glass bowl holding a bunch of
  green grapes. A table knife lies beside an open jar of Jif peanut butter, and
  a yellow sponge is at the back by the wall.
requests:
  - text: grab me a soda would you
    kind: category
    targets: [can-1, can-2]
  - text: where'd the Jif go? pass it over
    kind: brand
    targets: [jar-1]
  - text: anything here that'll wake me up? something with caffeine
    kind: property
    targets: [can-1, can-2, mug-1]
  - text: I just got back from a run and I'm parched
    kind: need
    targets: [can-1, can-2, bottle-1]
    why: hot coffee is not what a parched runner wants; the cold drinks are
  - text: some fruit please, just not the banana
    kind: negation
    targets: [apple-1, grapes-1]
  - text: I need something to spread this peanut butter with
    kind: use
    targets: [knife-1]
  - text: a cold drink, but nothing with sugar in it
    kind: combined
    targets: [bottle-1]
    why: both sodas are sugared, the coffee is hot; only the water is cold and sugar-free
objects:
  - {id: can-1, category: can, brand: coca-cola, contents: cola, state: cold, position: [-0.45, 0.20, 0.06]}
  - {id: can-2, category: can, brand: pepsi, contents: cola, position: [-0.38, 0.22, 0.06]}
  - {id: bottle-1, category: bottle, contents: water, state: cold, position: [-0.30, 0.25, 0.11]}
  - {id: mug-1, category: mug, contents: coffee, color: white, state: hot, position: [-0.05, 0.20, 0.05]}
  - {id: apple-1, category: apple, color: red, position: [0.10, 0.15, 0.04]}
  - {id: banana-1, category: banana, position: [0.18, 0.12, 0.02]}
  - {id: bowl-1, category: bowl, material: glass, position: [0.25, 0.25, 0.04]}
  - {id: grapes-1, category: grapes, color: green, in: bowl-1, position: [0.25, 0.25, 0.06]}
  - {id: knife-1, category: knife, kind: table knife, position: [0.35, 0.10, 0.01]}
  - {id: jar-1, category: jar, brand: jif, contents: peanut butter, state: open, position: [0.42, 0.18, 0.06]}
  - {id: sponge-1, category: sponge, color: yellow, position: [0.10, 0.50, 0.02]}
