name: g1-kitchen-sandwich-prep
batch: grounding-r1
description: >-
  Sandwich prep on the counter: a loaf of sourdough, a package of sliced turkey, a block of
  cheddar cheese, a head of lettuce, a tomato, a jar of Hellmann's mayo, a squeeze bottle
  of Heinz yellow mustard, a serrated bread knife, a butter knife and a cutting board.
requests:
- text: a knife
  targets: [breadknife-1, butterknife-1]
  kind: category
- text: the serrated knife
  targets: [breadknife-1]
  kind: combined
- text: some meat
  targets: [turkey-1]
  kind: category
- text: the Hellmann's or the mustard
  targets: [hellmanns-1, mustard-1]
  kind: alternative
- text: a vegetable
  targets: [lettuce-1, tomato-1]
  kind: category
  why: in the kitchen a tomato is treated as a vegetable
objects:
- id: sourdough-1
  category: bread
  position: [-0.492, 0.178, 0.04]
  kind: sourdough loaf
- id: turkey-1
  category: package
  position: [-0.33, 0.205, 0.04]
  contents: sliced turkey
- id: cheddar-1
  category: cheese
  position: [-0.143, 0.222, 0.04]
  kind: cheddar
  shape: block
- id: lettuce-1
  category: lettuce
  position: [-0.002, 0.207, 0.04]
  kind: head
- id: tomato-1
  category: tomato
  position: [0.155, 0.216, 0.04]
- id: hellmanns-1
  category: jar
  position: [0.319, 0.212, 0.06]
  brand: hellmann's
  contents: mayonnaise
- id: mustard-1
  category: bottle
  position: [0.472, 0.196, 0.12]
  brand: heinz
  contents: mustard
  color: yellow
- id: breadknife-1
  category: knife
  position: [-0.478, 0.411, 0.01]
  kind: bread knife
  edge: serrated
- id: butterknife-1
  category: knife
  position: [-0.316, 0.402, 0.01]
  kind: butter knife
- id: board-1
  category: cutting board
  position: [-0.166, 0.384, 0.04]
