name: r5a-child-kids-room
batch: "reading-r5a"
style: "child"
description: >
  This is my table in my room. There is my dinosaur and he is green and he is
  a T-rex and he is the best one. There are three crayons red and blue and
  yellow but the red one is broken because my brother sat on it. My cup is
  sparkly and it has a unicorn on it and there is juice in it. There is a book
  about space with a rocket on the front. And Mr Buttons is there, he is my
  teddy and he is brown. And my lego car that I built all by myself!
requests:
  - text: the broken crayon
    targets: [crayon-1]
  - text: can I have a crayon
    targets: [crayon-1, crayon-2, crayon-3]
  - text: give me Mr Buttons
    targets: [teddy-1]
  - text: the space book
    targets: [book-1]
  - text: my unicorn cup
    targets: [cup-1]
  - text: where's my dinosaur
    targets: [dinosaur-1]
objects:
  - {id: dinosaur-1, category: dinosaur, position: [-0.35, 0.40, 0.06], color: green, kind: t-rex}
  - {id: crayon-1, category: crayon, position: [-0.10, 0.15, 0.005], color: red, state: broken}
  - {id: crayon-2, category: crayon, position: [-0.05, 0.15, 0.005], color: blue}
  - {id: crayon-3, category: crayon, position: [0.00, 0.15, 0.005], color: yellow}
  - {id: cup-1, category: cup, position: [0.25, 0.20, 0.05], finish: sparkly, pattern: unicorn, contents: juice}
  - {id: book-1, category: book, position: [0.05, 0.45, 0.01], topic: space, cover: rocket}
  - {id: teddy-1, category: teddy bear, position: [0.40, 0.55, 0.10], name: mr buttons, color: brown}
  - {id: car-1, category: car, position: [-0.40, 0.15, 0.03], kind: lego}
