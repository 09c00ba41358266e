name: r13b-non-native-office
batch: "reading-r13b"
style: "non-native"
description: >
  On the desk is laptop, it is silver colour, and in front of him is keyboard,
  black. At right side there is two cups, the one is empty and other one have
  still tea inside. Also I have put the books one on other, three books, the big
  one is under. Near to the lamp is my glasses case, is brown. Please be careful,
  the scissors is also there on the left side.
requests:
  - text: give me the cup with the tea
    targets: [cup-2]
  - text: a cup
    targets: [cup-1, cup-2]
  - text: the big book
    targets: [book-1]
  - text: the book on top
    targets: [book-3]
  - text: my glasses case
    targets: [case-1]
  - text: pass the scissors
    targets: [scissors-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.00, 0.50, 0.01]
    color: silver
  - id: keyboard-1
    category: keyboard
    position: [0.00, 0.25, 0.015]
    color: black
  - id: cup-1
    category: cup
    position: [0.40, 0.25, 0.05]
    state: empty
  - id: cup-2
    category: cup
    position: [0.48, 0.35, 0.05]
    contents: tea
  - id: book-1
    category: book
    position: [0.35, 0.60, 0.02]
    size: 2
  - id: book-2
    category: book
    position: [0.35, 0.60, 0.055]
    rests_on: book-1
    size: 1
  - id: book-3
    category: book
    position: [0.35, 0.60, 0.08]
    rests_on: book-2
    size: 1
  - id: lamp-1
    category: lamp
    position: [-0.35, 0.60, 0.20]
  - id: case-1
    category: glasses case
    position: [-0.28, 0.52, 0.02]
    color: brown
  - id: scissors-1
    category: scissors
    position: [-0.45, 0.20, 0.01]
