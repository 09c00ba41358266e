name: g9b-bathroom-shelf
batch: "grounding-r9b"
description: >
  A bathroom shelf. There is a tube of Colgate toothpaste, a blue toothbrush and
  a green toothbrush in a glass cup, a bottle of Listerine mouthwash, and a
  stick of Old Spice deodorant. A pump bottle of Dove hand soap and a bottle of
  Head & Shoulders shampoo stand at the back. A disposable razor, a pair of
  tweezers, a box of cotton swabs and a jar of Vaseline are at the front.
requests:
  - text: could you pass me my toothbrush, the green one
    kind: category
    targets: [toothbrush-2]
  - text: the Head and Shoulders please
    kind: brand
    targets: [bottle-2]
  - text: my breath is awful after that garlic bread
    kind: need
    targets: [bottle-1, tube-1, toothbrush-1, toothbrush-2]
    why: mouthwash or brushing both fix bad breath
  - text: anything sharp up there?
    kind: property
    targets: [razor-1, tweezers-1]
  - text: got a splinter in my thumb, something to pull it out
    kind: use
    targets: [tweezers-1]
  - text: the toothbrush that's not the blue one
    kind: negation
    targets: [toothbrush-2]
  - text: my lips are so chapped
    kind: need
    targets: [jar-1]
  - text: is there any sunscreen
    kind: category
    targets: []
    why: nothing on the shelf is sunscreen
objects:
  - {id: tube-1, category: toothpaste, brand: colgate, position: [-0.20, 0.10, 0.02]}
  - {id: cup-1, category: cup, material: glass, position: [-0.10, 0.12, 0.05]}
  - {id: toothbrush-1, category: toothbrush, color: blue, in: cup-1, position: [-0.11, 0.12, 0.09]}
  - {id: toothbrush-2, category: toothbrush, color: green, in: cup-1, position: [-0.09, 0.12, 0.09]}
  - {id: bottle-1, category: bottle, brand: listerine, contents: mouthwash, position: [0.05, 0.15, 0.10]}
  - {id: deodorant-1, category: deodorant, brand: old spice, position: [0.15, 0.15, 0.06]}
  - {id: pump-1, category: pump bottle, brand: dove, contents: hand soap, position: [-0.15, 0.25, 0.09]}
  - {id: bottle-2, category: bottle, brand: head & shoulders, contents: shampoo, position: [0.10, 0.25, 0.11]}
  - {id: razor-1, category: razor, kind: disposable, position: [0.25, 0.05, 0.01]}
  - {id: tweezers-1, category: tweezers, position: [0.30, 0.08, 0.01]}
  - {id: box-1, category: box, contents: cotton swabs, position: [-0.30, 0.05, 0.03]}
  - {id: jar-1, category: jar, brand: vaseline, contents: petroleum jelly, position: [0.35, 0.15, 0.03]}
