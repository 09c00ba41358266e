name: r14b-chatty-prose-kids-room
batch: "reading-r14b"
style: "chatty-prose"
description: >-
  My son's desk in his bedroom is a disaster zone as usual, but at least I know
  where everything is at the moment. He's nine and has decided he is going to
  be an astronaut, so right in the middle there's a model rocket, white plastic
  with a red tip, that he built with his dad over the holidays and is terribly
  proud of. To the left of it he's got a jar of marbles, and behind that a
  half-finished Lego spaceship that I am not allowed to touch under any
  circumstances. There are two library books as well, one about planets and one
  about dinosaurs, which are due back on Friday, so please remind me. His water
  bottle, the green one, is right on the front edge where it will definitely
  get knocked off. Then there's the headlamp he insists on wearing to bed, a
  small alarm clock shaped like an owl that my mother gave him, and a single
  sock, which, honestly, I don't even want to know about.
requests:
  - text: the owl clock
    targets: [clock-1]
  - text: one of the library books
    targets: [book-1, book-2]
  - text: the dinosaur book
    targets: [book-2]
  - text: pass me his water bottle
    targets: [bottle-1]
  - text: the thing he wears to bed
    targets: [headlamp-1]
  - text: the rocket
    targets: [rocket-1]
objects:
  - id: rocket-1
    category: model rocket
    position: [0.00, 0.40, 0.15]
    color: white
    material: plastic
    tip: red
  - id: jar-1
    category: jar
    position: [-0.25, 0.40, 0.06]
    contents: marbles
  - id: spaceship-1
    category: spaceship
    position: [-0.25, 0.65, 0.06]
    brand: lego
    state: half-finished
  - id: book-1
    category: book
    position: [0.30, 0.55, 0.02]
    kind: library
    subject: planets
  - id: book-2
    category: book
    position: [0.45, 0.55, 0.02]
    kind: library
    subject: dinosaurs
  - id: bottle-1
    category: water bottle
    position: [0.15, 0.05, 0.11]
    color: green
  - id: headlamp-1
    category: headlamp
    position: [0.35, 0.25, 0.03]
  - id: clock-1
    category: alarm clock
    position: [-0.45, 0.60, 0.06]
    size: small
    shape: owl
  - id: sock-1
    category: sock
    position: [-0.40, 0.20, 0.01]
