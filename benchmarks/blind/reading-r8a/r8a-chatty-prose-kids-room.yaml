name: r8a-chatty-prose-kids-room
batch: "reading-r8a"
style: "chatty-prose"
description: >
  My son's desk, well, it's more of a little table really, is where absolutely everything ends up.
  Right now there's his dinosaur lunchbox, which I swear I asked him to bring downstairs yesterday,
  and a half-finished Lego spaceship that he will cry about for a week if it gets broken, so go
  gently. His crayons live in an old jam jar on the left. His library book, due back on Thursday
  (I've already paid one fine this term), is at the back, and I'm fairly sure his sketchbook is
  lying on top of it. Two apple juice boxes, one empty and one he hasn't even touched. And there's a
  torch he uses to read under the covers when he thinks we don't know, bless him, plus a tiny
  green plastic frog that goes everywhere with him.
requests:
  - text: can you get his library book
    targets: [book-1]
  - text: a juice box
    targets: [juice-box-1, juice-box-2]
  - text: the juice box that's still full
    targets: [juice-box-2]
  - text: where's the torch, pass it here
    targets: [torch-1]
  - text: the little frog
    targets: [frog-1]
  - text: the crayons
    targets: [jar-1]
  - text: his lunchbox
    targets: [lunchbox-1]
objects:
  - {id: lunchbox-1, category: lunchbox, position: [0.20, 0.25, 0.05], pattern: dinosaur}
  - {id: spaceship-1, category: spaceship, position: [0.00, 0.40, 0.06], brand: lego, state: half-finished}
  - {id: jar-1, category: jar, position: [-0.35, 0.35, 0.06], contents: crayons, kind: jam}
  - {id: book-1, category: book, position: [0.05, 0.65, 0.01], kind: library}
  - {id: sketchbook-1, category: sketchbook, position: [0.05, 0.65, 0.03], rests_on: book-1}
  - {id: juice-box-1, category: juice box, position: [0.30, 0.45, 0.05], flavor: apple, state: empty}
  - {id: juice-box-2, category: juice box, position: [0.36, 0.45, 0.05], flavor: apple, state: untouched}
  - {id: torch-1, category: torch, position: [-0.20, 0.15, 0.02]}
  - {id: frog-1, category: frog, position: [-0.05, 0.15, 0.01], size: tiny, color: green, material: plastic}
