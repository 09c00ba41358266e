name: r6b-child-kids-room
batch: "reading-r6b"
style: "child"
description: >
  This is my table in my room. I got my dinosaur he is green and he is a T-rex
  and his name is Chompy. My teddy is there too he is brown and he only has one
  eye cos the other one falled off. There is a tower I made out of lego it has
  red on the bottom then yellow then blue on the top and you cant knock it
  down!! My juice cup is the one with the frog on it. And my crayons, I have a
  red one and a purple one and the purple one is broke in half. Mummy says I
  have to tidy it up but I dont want to.
requests:
  - text: where's Chompy
    targets: [dino-1]
  - text: the blue lego on top
    targets: [brick-3]
  - text: the red lego
    targets: [brick-1]
  - text: a crayon
    targets: [crayon-1, crayon-2]
  - text: the broken crayon
    targets: [crayon-2]
  - text: the frog cup
    targets: [cup-1]
objects:
  - id: dino-1
    category: dinosaur
    position: [-0.35, 0.30, 0.06]
    color: green
    kind: t-rex
    name: chompy
  - id: teddy-1
    category: teddy bear
    position: [-0.10, 0.45, 0.10]
    color: brown
    state: one eye
  - id: brick-1
    category: lego brick
    position: [0.20, 0.40, 0.01]
    color: red
  - id: brick-2
    category: lego brick
    position: [0.20, 0.40, 0.03]
    rests_on: brick-1
    color: yellow
  - id: brick-3
    category: lego brick
    position: [0.20, 0.40, 0.05]
    rests_on: brick-2
    color: blue
  - id: cup-1
    category: cup
    position: [0.35, 0.20, 0.05]
    contents: juice
    pattern: frog
  - id: crayon-1
    category: crayon
    position: [0.00, 0.10, 0.005]
    color: red
  - id: crayon-2
    category: crayon
    position: [0.06, 0.12, 0.005]
    color: purple
    state: broken
