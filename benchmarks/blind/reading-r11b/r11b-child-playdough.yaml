name: r11b-child-playdough
batch: "reading-r11b"
style: "child"
description: >
  We are doing play dough at the little table!! There is a pot of red play dough and a pot
  of blue and the blue one has no lid because I lost it. There is a rolling pin it is plastic.
  And three cookie cutters, a star one and a heart one and a dinosaur one, the dinosaur is my
  favrite. I made a snake and it is green and it is really long. My sticker book is there
  too but dont get dough on it ok.
requests:
  - text: a cookie cutter
    targets: [cutter-1, cutter-2, cutter-3]
  - text: the star one
    targets: [cutter-1]
  - text: the blue play dough
    targets: [pot-2]
  - text: can you get the scissors
    targets: []
  - text: my snake
    targets: [snake-1]
  - text: the rolling pin
    targets: [pin-1]
objects:
  - {id: pot-1, category: pot, position: [-0.25, 0.35, 0.04], contents: red play dough}
  - {id: pot-2, category: pot, position: [-0.15, 0.35, 0.04], contents: blue play dough, state: no lid}
  - {id: pin-1, category: rolling pin, position: [0.05, 0.2, 0.02], material: plastic}
  - {id: cutter-1, category: cookie cutter, position: [0.25, 0.3, 0.01], shape: star}
  - {id: cutter-2, category: cookie cutter, position: [0.3, 0.22, 0.01], shape: heart}
  - {id: cutter-3, category: cookie cutter, position: [0.2, 0.15, 0.01], shape: dinosaur}
  - {id: snake-1, category: snake, position: [0.0, 0.08, 0.01], material: play dough, color: green, length: really long}
  - {id: book-1, category: sticker book, position: [-0.35, 0.1, 0.005]}
