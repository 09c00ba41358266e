name: r11b-stacks-piles-blocks
batch: "reading-r11b"
style: "stacks-piles"
description: >
  On the playroom table: a tower of wooden blocks five high. From the bottom it goes red,
  yellow, blue, blue, and a green one on top. Next to it, to the right, a shorter tower of
  three, all red. Behind them a messy pile of three picture books, and the top one is the
  dinosaur one. A teddy bear is sitting on the pile.
requests:
  - text: the green block
    targets: [block-5]
  - text: a blue block
    targets: [block-3, block-4]
  - text: the top block of the short tower
    targets: [block-8]
  - text: a red block
    targets: [block-1, block-6, block-7, block-8]
  - text: the dinosaur book
    targets: [book-3]
  - text: the bottom block of the tall tower
    targets: [block-1]
  - text: the teddy
    targets: [teddy-1]
objects:
  - {id: block-1, category: block, position: [-0.15, 0.25, 0.025], material: wooden, color: red}
  - {id: block-2, category: block, position: [-0.15, 0.25, 0.075], rests_on: block-1, material: wooden, color: yellow}
  - {id: block-3, category: block, position: [-0.15, 0.25, 0.125], rests_on: block-2, material: wooden, color: blue}
  - {id: block-4, category: block, position: [-0.15, 0.25, 0.175], rests_on: block-3, material: wooden, color: blue}
  - {id: block-5, category: block, position: [-0.15, 0.25, 0.225], rests_on: block-4, material: wooden, color: green}
  - {id: block-6, category: block, position: [0.05, 0.25, 0.025], material: wooden, color: red}
  - {id: block-7, category: block, position: [0.05, 0.25, 0.075], rests_on: block-6, material: wooden, color: red}
  - {id: block-8, category: block, position: [0.05, 0.25, 0.125], rests_on: block-7, material: wooden, color: red}
  - {id: book-1, category: book, position: [-0.05, 0.5, 0.01], kind: picture book}
  - {id: book-2, category: book, position: [-0.03, 0.51, 0.03], rests_on: book-1, kind: picture book}
  - {id: book-3, category: book, position: [-0.06, 0.49, 0.05], rests_on: book-2, kind: picture book, subject: dinosaurs}
  - {id: teddy-1, category: teddy bear, position: [-0.06, 0.49, 0.16], rests_on: book-3}
