name: r4b-child-kidsroom
batch: "reading-r4b"
style: "child"
description: >
  On my table there is my dinosaur he is green and he is a T rex and he is the
  best. And there is my crayon box and it has got all the colours but not the white
  one because I lost it. My teddy is sitting next to the dinosaur his name is Mr
  Buttons. There is a red car and a blue car and the blue car is faster. And my
  water bottle with unicorns on. And there is a apple my mum gave me but I dont
  want it.
requests:
  - text: give me Mr Buttons
    targets: [teddy-1]
  - text: the fast car
    targets: [car-2]
  - text: a car
    targets: [car-1, car-2]
  - text: my unicorn bottle
    targets: [bottle-1]
  - text: the white crayon
    targets: []
  - text: the T rex
    targets: [dinosaur-1]
objects:
  - {id: dinosaur-1, category: dinosaur, color: green, kind: t rex, position: [-0.20, 0.40, 0.06]}
  - {id: crayon-box-1, category: box, contents: crayons, position: [0.20, 0.50, 0.03]}
  - {id: teddy-1, category: teddy bear, name: mr buttons, position: [-0.05, 0.45, 0.10]}
  - {id: car-1, category: car, color: red, position: [0.10, 0.20, 0.02]}
  - {id: car-2, category: car, color: blue, speed: faster, position: [0.25, 0.20, 0.02]}
  - {id: bottle-1, category: water bottle, pattern: unicorns, position: [0.40, 0.45, 0.10]}
  - {id: apple-1, category: apple, position: [-0.35, 0.20, 0.04]}
