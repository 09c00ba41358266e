name: r5b-child-classroom
batch: "reading-r5b"
style: "child"
description: >
  On our table at school we have got the glue stick and the big scissors that
  are only for the teacher and the small scissors that are for us. There are
  four pencils. Three are sharp and one is not sharp. Mrs Patel put a star
  sticker on my paper because I did good writing, and my paper is on the table
  too. There is a pencil sharpener and it looks like a apple.
requests:
  - text: a sharp pencil
    targets: [pencil-1, pencil-2, pencil-3]
  - text: the pencil that isn't sharp
    targets: [pencil-4]
  - text: the small scissors
    targets: [scissors-2]
  - text: scissors
    targets: [scissors-1, scissors-2]
  - text: the star sticker
    targets: [sticker-1]
  - text: a rubber
    targets: []
  - text: my paper
    targets: [paper-1]
objects:
  - {id: gluestick-1, category: glue stick, position: [-0.35, 0.30, 0.02]}
  - {id: scissors-1, category: scissors, position: [-0.20, 0.45, 0.01], size: 2}
  - {id: scissors-2, category: scissors, position: [-0.20, 0.20, 0.01], size: 1}
  - {id: pencil-1, category: pencil, position: [0.05, 0.35, 0.01], state: sharp}
  - {id: pencil-2, category: pencil, position: [0.09, 0.35, 0.01], state: sharp}
  - {id: pencil-3, category: pencil, position: [0.13, 0.35, 0.01], state: sharp}
  - {id: pencil-4, category: pencil, position: [0.17, 0.36, 0.01], state: not sharp}
  - {id: paper-1, category: paper, position: [0.10, 0.12, 0.001]}
  - {id: sticker-1, category: sticker, position: [0.12, 0.14, 0.002], rests_on: paper-1, shape: star}
  - {id: sharpener-1, category: pencil sharpener, position: [0.35, 0.25, 0.02], shape: apple}
