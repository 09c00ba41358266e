name: r6a-child-kids-room
batch: "reading-r6a"
style: "child"
description: >
  this is my table in my room. it has got my dinosaurs on it, a big green t-rex and a little
  orange one thats a stegosaurus. my crayons are in the box but the purple one is out cos i was
  using it. theres a picture i drawed of mummy. and my juice cup with the lid. and my lego tower,
  its a red one at the bottom and two blue ones on top
requests:
  - text: "give me the t-rex"
    targets: [dino-1]
  - text: "a dinosaur"
    targets: [dino-1, dino-2]
  - text: "the purple crayon"
    targets: [crayon-1]
  - text: "the red lego"
    targets: [brick-1]
  - text: "a blue lego"
    targets: [brick-2, brick-3]
  - text: "the crayon box"
    targets: [box-1]
  - text: "my juice"
    targets: [cup-1]
objects:
  - id: dino-1
    category: dinosaur
    position: [-0.3, 0.5, 0.08]
    kind: t-rex
    color: green
    size: 2
  - id: dino-2
    category: dinosaur
    position: [-0.12, 0.5, 0.04]
    kind: stegosaurus
    color: orange
    size: 1
  - id: box-1
    category: box
    position: [0.15, 0.5, 0.03]
    contents: crayons
  - id: crayon-1
    category: crayon
    position: [0.05, 0.25, 0.005]
    color: purple
  - id: picture-1
    category: picture
    position: [-0.1, 0.2, 0.001]
    subject: mummy
  - id: cup-1
    category: cup
    position: [0.35, 0.25, 0.06]
    kind: juice
    feature: lid
  - id: brick-1
    category: lego brick
    position: [0.35, 0.6, 0.01]
    color: red
  - id: brick-2
    category: lego brick
    position: [0.35, 0.6, 0.03]
    rests_on: brick-1
    color: blue
  - id: brick-3
    category: lego brick
    position: [0.35, 0.6, 0.05]
    rests_on: brick-2
    color: blue
