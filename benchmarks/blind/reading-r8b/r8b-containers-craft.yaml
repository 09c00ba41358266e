name: r8b-containers-craft
batch: "reading-r8b"
style: "containers"
description: >
  Craft table in the spare room. The old shoebox holds all the embroidery
  bits: inside it is a little tin of needles and four reels of thread, two
  red, one white and one navy. Beside the shoebox is a glass jar full of
  buttons. My zip pencil case is open with two pencils and an eraser in it.
  I use a chipped mug as a brush pot, and there are three paintbrushes
  standing in it. Plus a roll of tape just lying loose at the front.
requests:
  - text: the needles
    targets: [tin-1]
  - text: red thread
    targets: [thread-1, thread-2]
  - text: the navy thread
    targets: [thread-4]
  - text: a paintbrush
    targets: [brush-1, brush-2, brush-3]
  - text: the rubber
    targets: [eraser-1]
  - text: a pencil
    targets: [pencil-1, pencil-2]
  - text: the button jar
    targets: [jar-1]
objects:
  - id: shoebox-1
    category: shoebox
    age: old
    position: [-0.3, 0.5, 0.06]
  - id: tin-1
    category: tin
    contents: needles
    size: little
    in: shoebox-1
    position: [-0.36, 0.5, 0.02]
  - id: thread-1
    category: thread
    color: red
    in: shoebox-1
    position: [-0.3, 0.46, 0.025]
  - id: thread-2
    category: thread
    color: red
    in: shoebox-1
    position: [-0.26, 0.46, 0.025]
  - id: thread-3
    category: thread
    color: white
    in: shoebox-1
    position: [-0.3, 0.54, 0.025]
  - id: thread-4
    category: thread
    color: navy
    in: shoebox-1
    position: [-0.26, 0.54, 0.025]
  - id: jar-1
    category: jar
    material: glass
    contents: buttons
    position: [-0.05, 0.55, 0.07]
  - id: pencil-case-1
    category: pencil case
    kind: zip
    state: open
    position: [0.25, 0.35, 0.02]
  - id: pencil-1
    category: pencil
    in: pencil-case-1
    position: [0.22, 0.35, 0.015]
  - id: pencil-2
    category: pencil
    in: pencil-case-1
    position: [0.25, 0.35, 0.015]
  - id: eraser-1
    category: eraser
    in: pencil-case-1
    position: [0.29, 0.35, 0.015]
  - id: mug-1
    category: mug
    state: chipped
    position: [0.4, 0.6, 0.05]
  - id: brush-1
    category: paintbrush
    in: mug-1
    position: [0.39, 0.6, 0.1]
  - id: brush-2
    category: paintbrush
    in: mug-1
    position: [0.4, 0.61, 0.1]
  - id: brush-3
    category: paintbrush
    in: mug-1
    position: [0.41, 0.6, 0.1]
  - id: tape-1
    category: tape
    position: [0.0, 0.1, 0.02]
