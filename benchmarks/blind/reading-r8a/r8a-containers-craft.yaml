name: r8a-containers-craft
batch: "reading-r8a"
style: "containers"
description: >
  The craft table is basically all containers at this point. A shoebox full of ribbon scraps sits
  at the back. In front of it is a mason jar of buttons, and next to that a mug with three
  paintbrushes standing in it, one fat and two thin. The zip pencil case is open and has two glue
  sticks and a pair of pinking shears in it. There's also a plastic tub with its lid on, and inside
  the tub is a little tin of silver glitter.
requests:
  - text: I need the glitter
    targets: [tin-1]
  - text: a paintbrush
    targets: [brush-1, brush-2, brush-3]
  - text: the fat brush
    targets: [brush-1]
  - text: a thin brush
    targets: [brush-2, brush-3]
  - text: pass me a glue stick
    targets: [glue-stick-1, glue-stick-2]
  - text: the jar of buttons
    targets: [jar-1]
  - text: the pinking shears
    targets: [shears-1]
objects:
  - {id: box-1, category: shoebox, position: [0.00, 0.70, 0.06], contents: ribbon scraps}
  - {id: jar-1, category: jar, position: [0.00, 0.45, 0.06], kind: mason, contents: buttons}
  - {id: mug-1, category: mug, position: [0.15, 0.45, 0.05]}
  - {id: brush-1, category: paintbrush, position: [0.15, 0.45, 0.10], in: mug-1, size: 2}
  - {id: brush-2, category: paintbrush, position: [0.14, 0.46, 0.10], in: mug-1, size: 1}
  - {id: brush-3, category: paintbrush, position: [0.16, 0.44, 0.10], in: mug-1, size: 1}
  - {id: case-1, category: pencil case, position: [-0.30, 0.25, 0.03], state: open}
  - {id: glue-stick-1, category: glue stick, position: [-0.33, 0.25, 0.02], in: case-1}
  - {id: glue-stick-2, category: glue stick, position: [-0.30, 0.25, 0.02], in: case-1}
  - {id: shears-1, category: shears, position: [-0.26, 0.25, 0.02], in: case-1, kind: pinking}
  - {id: tub-1, category: tub, position: [0.35, 0.30, 0.06], material: plastic}
  - {id: lid-1, category: lid, position: [0.35, 0.30, 0.125], rests_on: tub-1}
  - {id: tin-1, category: tin, position: [0.35, 0.30, 0.03], in: tub-1, contents: glitter, color: silver, size: little}
