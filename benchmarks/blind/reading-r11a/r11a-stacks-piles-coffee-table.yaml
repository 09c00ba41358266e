name: r11a-stacks-piles-coffee-table
batch: "reading-r11a"
style: "stacks-piles"
description: >
  There's a pile of books on the corner of the coffee table. From the bottom up: a big
  atlas, a red hardback dictionary, two paperbacks (the lower one is a crime novel, the
  upper one is poetry), and on the very top a small notebook with a pen lying on it.
  Next to the pile is a little tower of three coasters, cork, cork and then a metal one
  on top. The laptop is in the middle, closed, with my phone lying on it.
requests:
  - text: "the dictionary"
    targets: [dictionary-1]
  - text: "the poetry book"
    targets: [book-2]
  - text: "a paperback"
    targets: [book-1, book-2]
  - text: "the atlas at the bottom"
    targets: [atlas-1]
  - text: "a cork coaster"
    targets: [coaster-1, coaster-2]
  - text: "the metal coaster"
    targets: [coaster-3]
  - text: "my phone"
    targets: [phone-1]
objects:
  - id: atlas-1
    category: atlas
    position: [-0.45, 0.6, 0.015]
    size: big
  - id: dictionary-1
    category: dictionary
    position: [-0.45, 0.6, 0.05]
    rests_on: atlas-1
    color: red
    kind: hardback
  - id: book-1
    category: book
    position: [-0.45, 0.6, 0.08]
    rests_on: dictionary-1
    kind: paperback
    genre: crime
  - id: book-2
    category: book
    position: [-0.45, 0.6, 0.1]
    rests_on: book-1
    kind: paperback
    genre: poetry
  - id: notebook-1
    category: notebook
    position: [-0.45, 0.6, 0.115]
    rests_on: book-2
    size: small
  - id: pen-1
    category: pen
    position: [-0.45, 0.6, 0.125]
    rests_on: notebook-1
  - id: coaster-1
    category: coaster
    position: [-0.25, 0.6, 0.003]
    material: cork
  - id: coaster-2
    category: coaster
    position: [-0.25, 0.6, 0.009]
    rests_on: coaster-1
    material: cork
  - id: coaster-3
    category: coaster
    position: [-0.25, 0.6, 0.014]
    rests_on: coaster-2
    material: metal
  - id: laptop-1
    category: laptop
    position: [0.05, 0.4, 0.01]
    state: closed
  - id: phone-1
    category: phone
    position: [0.05, 0.4, 0.025]
    rests_on: laptop-1
