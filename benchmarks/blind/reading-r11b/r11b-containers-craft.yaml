name: r11b-containers-craft
batch: "reading-r11b"
style: "containers"
description: >
  On the craft table there's a mason jar crammed with paintbrushes, and a shoebox with the
  pencil case inside it; in the pencil case are three pencils, two plain HB ones and one red
  colouring pencil. The glue stick is in a little plastic bag so it doesn't dry out. There's
  a tub of silver glitter with the lid on, thank goodness, and a cup of murky rinsing water
  at the back.
requests:
  - text: I need a pencil
    targets: [pencil-1, pencil-2, pencil-3]
  - text: the red pencil
    targets: [pencil-3]
  - text: the pencil case
    targets: [case-1]
  - text: pass me the glue stick
    targets: [glue-1]
  - text: the glitter
    targets: [tub-1]
  - text: the jar of brushes
    targets: [jar-1]
  - text: the shoebox
    targets: [box-1]
objects:
  - {id: jar-1, category: jar, position: [-0.4, 0.4, 0.08], kind: mason jar, contents: paintbrushes}
  - {id: box-1, category: box, position: [0.0, 0.4, 0.06], kind: shoebox}
  - {id: case-1, category: pencil case, position: [0.0, 0.4, 0.03], in: box-1}
  - {id: pencil-1, category: pencil, position: [-0.02, 0.4, 0.03], in: case-1, kind: hb}
  - {id: pencil-2, category: pencil, position: [0.0, 0.4, 0.03], in: case-1, kind: hb}
  - {id: pencil-3, category: pencil, position: [0.02, 0.4, 0.03], in: case-1, color: red, kind: colouring pencil}
  - {id: bag-1, category: bag, position: [0.3, 0.2, 0.015], material: plastic, size: little}
  - {id: glue-1, category: glue stick, position: [0.3, 0.2, 0.015], in: bag-1}
  - {id: tub-1, category: tub, position: [-0.2, 0.15, 0.03], contents: glitter, color: silver, state: lid on}
  - {id: cup-1, category: cup, position: [0.35, 0.55, 0.05], contents: water, state: murky}
