name: "r3a-non-native-desk"
style: "non-native"
batch: "reading-r3a"
description: >
  My desk have many things. On left side is the pack of printer paper, and on
  it is staying my calculator. In the middle is the keyboard, and before the
  keyboard the mouse. At right side are three books which make a tower, the
  most big one is down, the most small is up. Also there is a cup with pencils
  inside, I think five pencils, it is behind of the books.
requests:
  - text: "give me the calculator"
    targets: ["calc-1"]
  - text: "the printer paper"
    targets: ["pack-1"]
  - text: "the biggest book"
    targets: ["book-1"]
  - text: "a pencil"
    targets: ["pencil-1", "pencil-2", "pencil-3", "pencil-4", "pencil-5"]
  - text: "the book on the top"
    targets: ["book-3"]
objects:
  - id: "pack-1"
    category: "pack"
    position: [-0.40, 0.40, 0.03]
    contents: "printer paper"
  - id: "calc-1"
    category: "calculator"
    position: [-0.40, 0.40, 0.07]
    rests_on: "pack-1"
  - id: "keyboard-1"
    category: "keyboard"
    position: [0.00, 0.45, 0.015]
  - id: "mouse-1"
    category: "mouse"
    position: [0.00, 0.25, 0.02]
  - id: "book-1"
    category: "book"
    position: [0.35, 0.40, 0.02]
    size: 3
  - id: "book-2"
    category: "book"
    position: [0.35, 0.40, 0.06]
    rests_on: "book-1"
    size: 2
  - id: "book-3"
    category: "book"
    position: [0.35, 0.40, 0.09]
    rests_on: "book-2"
    size: 1
  - id: "cup-1"
    category: "cup"
    position: [0.35, 0.70, 0.05]
  - id: "pencil-1"
    category: "pencil"
    position: [0.34, 0.70, 0.09]
    in: "cup-1"
  - id: "pencil-2"
    category: "pencil"
    position: [0.36, 0.70, 0.09]
    in: "cup-1"
  - id: "pencil-3"
    category: "pencil"
    position: [0.35, 0.69, 0.09]
    in: "cup-1"
  - id: "pencil-4"
    category: "pencil"
    position: [0.35, 0.71, 0.09]
    in: "cup-1"
  - id: "pencil-5"
    category: "pencil"
    position: [0.35, 0.70, 0.09]
    in: "cup-1"
