name: "r3b-rows-grids-spice-jars"
style: "rows-grids"
batch: "reading-r3b"
description: >
  The spice rack's been cleared onto the kitchen table: nine little glass jars
  in a 3 by 3 grid. The front row is all paprika. In the middle row the first
  two are cumin and the third one is empty. The back row is all cinnamon.
requests:
  - text: "the empty jar"
    targets: ["jar-6"]
  - text: "a jar of cumin"
    targets: ["jar-4", "jar-5"]
  - text: "the back left jar"
    targets: ["jar-7"]
  - text: "the paprika in the middle of the front row"
    targets: ["jar-2"]
  - text: "some cinnamon"
    targets: ["jar-7", "jar-8", "jar-9"]
objects:
  - id: "jar-1"
    category: "jar"
    position: [-0.1, 0.25, 0.04]
    material: "glass"
    contents: "paprika"
  - id: "jar-2"
    category: "jar"
    position: [0.0, 0.25, 0.04]
    material: "glass"
    contents: "paprika"
  - id: "jar-3"
    category: "jar"
    position: [0.1, 0.25, 0.04]
    material: "glass"
    contents: "paprika"
  - id: "jar-4"
    category: "jar"
    position: [-0.1, 0.35, 0.04]
    material: "glass"
    contents: "cumin"
  - id: "jar-5"
    category: "jar"
    position: [0.0, 0.35, 0.04]
    material: "glass"
    contents: "cumin"
  - id: "jar-6"
    category: "jar"
    position: [0.1, 0.35, 0.04]
    material: "glass"
    state: "empty"
  - id: "jar-7"
    category: "jar"
    position: [-0.1, 0.45, 0.04]
    material: "glass"
    contents: "cinnamon"
  - id: "jar-8"
    category: "jar"
    position: [0.0, 0.45, 0.04]
    material: "glass"
    contents: "cinnamon"
  - id: "jar-9"
    category: "jar"
    position: [0.1, 0.45, 0.04]
    material: "glass"
    contents: "cinnamon"
