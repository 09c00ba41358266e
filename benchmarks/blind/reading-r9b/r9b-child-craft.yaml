name: r9b-child-craft
batch: "reading-r9b"
style: "child"
description: >
  We are doing crafts!!! There is glue and glitter, pink glitter and gold glitter. And the
  scissors that are for kids with the round ends. I have a paper plate and I am making it a
  lion face. There is 2 googly eyes on it already. Also some pipe cleaners but I dont know how
  many maybe 3.
requests:
  - text: pass the gold glitter
    targets: [glitter-2]
  - text: glitter
    targets: [glitter-1, glitter-2]
  - text: the kids scissors
    targets: [scissors-1]
  - text: a googly eye
    targets: [eye-1, eye-2]
  - text: the glue
    targets: [glue-1]
objects:
  - {id: glue-1, category: glue, position: [-0.3, 0.3, 0.05]}
  - {id: glitter-1, category: glitter, color: pink, position: [-0.15, 0.4, 0.04]}
  - {id: glitter-2, category: glitter, color: gold, position: [-0.05, 0.4, 0.04]}
  - {id: scissors-1, category: scissors, kind: round-ended, position: [0.3, 0.2, 0.01]}
  - {id: plate-1, category: paper plate, position: [0.0, 0.15, 0.005]}
  - {id: eye-1, category: googly eye, rests_on: plate-1, position: [-0.03, 0.17, 0.01]}
  - {id: eye-2, category: googly eye, rests_on: plate-1, position: [0.03, 0.17, 0.01]}
  - {id: pipe-1, category: pipe cleaner, position: [0.25, 0.4, 0.005]}
  - {id: pipe-2, category: pipe cleaner, position: [0.28, 0.42, 0.005]}
  - {id: pipe-3, category: pipe cleaner, position: [0.31, 0.44, 0.005]}
