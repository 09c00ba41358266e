name: r5b-stacks-piles-book-tower
batch: "reading-r5b"
style: "stacks-piles"
description: >
  There's a tower of books on the left corner of my desk. From the bottom up: a
  thick dictionary, a red cookbook, two paperbacks, and on the very top a small
  potted cactus, which is a terrible idea, I know. Next to it is a shorter pile,
  three notebooks stacked up, the middle one yellow, with my coffee mug resting
  on top of the lot.
requests:
  - text: the dictionary
    targets: [book-1]
  - text: a paperback
    targets: [book-3, book-4]
  - text: the yellow notebook
    targets: [notebook-2]
  - text: grab the cactus before it falls
    targets: [cactus-1]
  - text: my mug
    targets: [mug-1]
  - text: the cookbook
    targets: [book-2]
  - text: the top notebook
    targets: [notebook-3]
objects:
  - {id: book-1, category: book, position: [-0.45, 0.40, 0.03], kind: dictionary, thickness: thick}
  - {id: book-2, category: book, position: [-0.45, 0.40, 0.075], rests_on: book-1, kind: cookbook, color: red}
  - {id: book-3, category: book, position: [-0.45, 0.40, 0.10], rests_on: book-2, kind: paperback}
  - {id: book-4, category: book, position: [-0.45, 0.40, 0.12], rests_on: book-3, kind: paperback}
  - {id: cactus-1, category: cactus, position: [-0.45, 0.40, 0.18], rests_on: book-4, size: small, state: potted}
  - {id: notebook-1, category: notebook, position: [-0.25, 0.40, 0.005]}
  - {id: notebook-2, category: notebook, position: [-0.25, 0.40, 0.015], rests_on: notebook-1, color: yellow}
  - {id: notebook-3, category: notebook, position: [-0.25, 0.40, 0.025], rests_on: notebook-2}
  - {id: mug-1, category: mug, position: [-0.25, 0.40, 0.08], rests_on: notebook-3, kind: coffee}
