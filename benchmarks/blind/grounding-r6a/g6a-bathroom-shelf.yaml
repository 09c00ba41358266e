name: g6a-bathroom-shelf
batch: "grounding-r6a"
description: >
  A bathroom shelf with a blue toothbrush and a pink toothbrush, a tube of
  Colgate toothpaste, a bottle of Head & Shoulders shampoo, a bottle of
  Listerine mouthwash, a Gillette razor, a can of Barbasol shaving cream, a
  Dove deodorant stick, a pack of Oral-B dental floss, a small bottle of
  Advil, a jar of cotton balls and a black comb.
requests:
  - text: I've got a date in ten minutes and I smell like the gym.
    kind: need
    targets: [deodorant-1]
  - text: Can you grab my Barbasol?
    kind: brand
    targets: [can-1]
  - text: My toothbrush, the one that isn't pink.
    kind: negation
    targets: [toothbrush-1]
  - text: I need something to get this spinach out from between my teeth.
    kind: use
    targets: [floss-1, toothbrush-1, toothbrush-2]
    why: Floss is the obvious tool, but a toothbrush would also do the job.
  - text: Anything minty up there?
    kind: property
    targets: [bottle-2, tube-1]
    why: Listerine and Colgate toothpaste are mint-flavoured.
  - text: The comb or the razor, I don't mind which.
    kind: alternative
    targets: [comb-1, razor-1]
  - text: Do we have any painkillers on that shelf?
    kind: category
    targets: [bottle-3]
  - text: A bottle, just not the shampoo.
    kind: combined
    targets: [bottle-2, bottle-3]
objects:
  - id: toothbrush-1
    category: toothbrush
    color: blue
    position: [-0.25, 0.1, 0.1]
  - id: toothbrush-2
    category: toothbrush
    color: pink
    position: [-0.22, 0.1, 0.1]
  - id: tube-1
    category: tube
    brand: colgate
    contents: toothpaste
    position: [-0.15, 0.1, 0.03]
  - id: bottle-1
    category: bottle
    brand: head & shoulders
    contents: shampoo
    position: [0.0, 0.12, 0.1]
  - id: bottle-2
    category: bottle
    brand: listerine
    contents: mouthwash
    position: [0.08, 0.12, 0.11]
  - id: razor-1
    category: razor
    brand: gillette
    position: [0.15, 0.08, 0.01]
  - id: can-1
    category: can
    brand: barbasol
    contents: shaving cream
    position: [0.2, 0.12, 0.09]
  - id: deodorant-1
    category: deodorant
    brand: dove
    position: [0.27, 0.1, 0.06]
  - id: floss-1
    category: dental floss
    brand: oral-b
    position: [-0.08, 0.06, 0.01]
  - id: bottle-3
    category: bottle
    brand: advil
    contents: ibuprofen
    position: [0.33, 0.1, 0.04]
  - id: jar-1
    category: jar
    contents: cotton balls
    position: [0.4, 0.12, 0.06]
  - id: comb-1
    category: comb
    color: black
    position: [-0.35, 0.06, 0.005]
