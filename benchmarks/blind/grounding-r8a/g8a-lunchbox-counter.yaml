name: g8a-lunchbox-counter
batch: "grounding-r8a"
description: >
  A kitchen counter where school lunches are being packed: an open blue
  lunchbox with a peanut butter and jelly sandwich and a clementine already in
  it, an open green lunchbox that is still empty, a turkey sandwich in a zip
  bag, a strawberry Go-Gurt yogurt tube, a Capri Sun pouch, a small carton of
  chocolate milk, a bag of baby carrots, a granola bar, a box of plastic wrap,
  and a ziploc bag of pretzels.
requests:
  - text: a drink to go in the lunchbox
    kind: category
    targets: [pouch-1, carton-1]
  - text: He needs a sandwich with no peanuts. His school is nut-free.
    kind: negation
    targets: [sandwich-1]
  - text: Something crunchy for the green one.
    kind: property
    targets: [bag-1, bag-2, bar-1]
    why: carrots and pretzels are crunchy, and many granola bars are too
  - text: Grab a Capri Sun, would you?
    kind: brand
    targets: [pouch-1]
  - text: The sandwich that's already in the blue lunchbox.
    kind: reference
    targets: [sandwich-2]
  - text: The clementine or some carrots, something healthy.
    kind: alternative
    targets: [clementine-1, bag-1]
  - text: I need something to wrap up the other half of this sandwich.
    kind: use
    targets: [box-1]
  - text: a strawberry dairy snack
    kind: combined
    targets: [tube-1]
objects:
  - {id: lunchbox-1, category: lunchbox, color: blue, state: open, position: [-0.35, 0.35, 0.05]}
  - {id: sandwich-2, category: sandwich, filling: peanut butter and jelly, in: lunchbox-1, position: [-0.37, 0.35, 0.04]}
  - {id: clementine-1, category: clementine, in: lunchbox-1, position: [-0.31, 0.37, 0.04]}
  - {id: lunchbox-2, category: lunchbox, color: green, state: empty, position: [0.35, 0.35, 0.05]}
  - {id: sandwich-1, category: sandwich, filling: turkey, wrapping: zip bag, position: [-0.05, 0.25, 0.03]}
  - {id: tube-1, category: yogurt tube, brand: go-gurt, flavor: strawberry, position: [0.05, 0.15, 0.01]}
  - {id: pouch-1, category: juice pouch, brand: capri sun, position: [0.12, 0.20, 0.01]}
  - {id: carton-1, category: carton, contents: chocolate milk, size: small, position: [0.20, 0.50, 0.05]}
  - {id: bag-1, category: bag, contents: baby carrots, position: [-0.15, 0.50, 0.03]}
  - {id: bar-1, category: granola bar, position: [0.10, 0.40, 0.01]}
  - {id: box-1, category: box, contents: plastic wrap, position: [0.50, 0.60, 0.03]}
  - {id: bag-2, category: ziploc bag, contents: pretzels, position: [0.00, 0.55, 0.03]}
