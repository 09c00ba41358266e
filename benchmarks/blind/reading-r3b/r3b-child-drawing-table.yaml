name: "r3b-child-drawing-table"
style: "child"
batch: "reading-r3b"
description: >
  on my drawing table there is a big piece of paper and crayons. a red one and
  a blue one and a green one and two yellow ones. the green one is broken. and
  my glitter glue its pink. and my sticker book with unicorns on it. mummy
  took the scissors away cos i cut my hair with them.
requests:
  - text: "a yellow crayon"
    targets: ["crayon-4", "crayon-5"]
  - text: "the glitter glue"
    targets: ["glue-1"]
  - text: "give me the scissors"
    targets: []
  - text: "the broken crayon"
    targets: ["crayon-3"]
objects:
  - id: "paper-1"
    category: "paper"
    position: [0.0, 0.45, 0.001]
  - id: "crayon-1"
    category: "crayon"
    position: [-0.35, 0.2, 0.005]
    color: "red"
  - id: "crayon-2"
    category: "crayon"
    position: [-0.3, 0.2, 0.005]
    color: "blue"
  - id: "crayon-3"
    category: "crayon"
    position: [-0.25, 0.2, 0.005]
    color: "green"
    state: "broken"
  - id: "crayon-4"
    category: "crayon"
    position: [-0.2, 0.2, 0.005]
    color: "yellow"
  - id: "crayon-5"
    category: "crayon"
    position: [-0.15, 0.2, 0.005]
    color: "yellow"
  - id: "glue-1"
    category: "glitter glue"
    position: [0.3, 0.2, 0.03]
    color: "pink"
  - id: "book-1"
    category: "sticker book"
    position: [0.4, 0.5, 0.01]
    pattern: "unicorns"
