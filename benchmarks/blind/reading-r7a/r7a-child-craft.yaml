name: r7a-child-craft
batch: "reading-r7a"
style: "child"
description: >
  we made a castle out of a shoe box and its on the table!!
  theres the purple glue stick and theres the scissors that are for kids they are orange.
  and theres three pompoms a red one and two white ones, the white ones are for snow.
  I put the googly eyes in a little pot so they dont get lost.
  my drawing of a cat is next to the castle but the paint is still wet so dont touch it
requests:
  - text: a white pompom
    targets: [pompom-2, pompom-3]
  - text: can I have the scissors
    targets: [scissors-1]
  - text: the googly eyes
    targets: [pot-1]
  - text: glue stick please
    targets: [glue-1]
  - text: your cat picture
    targets: [drawing-1]
  - text: the red pompom
    targets: [pompom-1]
objects:
  - id: castle-1
    category: castle
    material: shoe box
    position: [0.00, 0.50, 0.08]
  - id: glue-1
    category: glue stick
    color: purple
    position: [-0.40, 0.20, 0.02]
  - id: scissors-1
    category: scissors
    color: orange
    kind: kids
    position: [-0.25, 0.15, 0.01]
  - id: pompom-1
    category: pompom
    color: red
    position: [0.20, 0.15, 0.015]
  - id: pompom-2
    category: pompom
    color: white
    position: [0.26, 0.18, 0.015]
  - id: pompom-3
    category: pompom
    color: white
    position: [0.30, 0.14, 0.015]
  - id: pot-1
    category: pot
    contents: googly eyes
    position: [-0.10, 0.25, 0.02]
  - id: drawing-1
    category: drawing
    subject: cat
    state: wet
    position: [0.30, 0.50, 0.001]
