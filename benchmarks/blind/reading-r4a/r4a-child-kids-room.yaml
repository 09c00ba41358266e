name: r4a-child-kids-room
batch: "reading-r4a"
style: "child"
description: >
  on my table there is my dinosaur and my other dinosaur. the green one is a t
  rex and the purple one has a really really long neck. and theres my crayons
  in the box but the red crayon is out because i was drawing with it. and a
  apple juice box. my teddy is sitting on the table too hes called Mr Buttons
  and hes my best. theres a drawing of our cat but its not finished yet.
requests:
  - text: "can you get the T. rex"
    targets: [dino-1]
  - text: "a dinosaur"
    targets: [dino-1, dino-2]
  - text: "Mr Buttons please"
    targets: [teddy-1]
  - text: "the red crayon"
    targets: [crayon-1]
  - text: "my juice"
    targets: [juice-1]
objects:
  - id: dino-1
    category: dinosaur
    position: [-0.3, 0.4, 0.05]
    color: green
    kind: t rex
  - id: dino-2
    category: dinosaur
    position: [-0.1, 0.45, 0.06]
    color: purple
    kind: long neck
  - id: box-1
    category: box
    position: [0.2, 0.5, 0.02]
    contents: crayons
  - id: crayon-1
    category: crayon
    position: [0.1, 0.25, 0.005]
    color: red
  - id: juice-1
    category: juice box
    position: [0.35, 0.45, 0.05]
    flavor: apple
  - id: teddy-1
    category: teddy bear
    position: [0.45, 0.65, 0.12]
    name: mr buttons
  - id: drawing-1
    category: drawing
    position: [0.0, 0.2, 0.001]
    subject: cat
    state: not finished
