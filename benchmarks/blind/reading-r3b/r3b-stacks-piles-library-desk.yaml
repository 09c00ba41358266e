name: "r3b-stacks-piles-library-desk"
style: "stacks-piles"
batch: "reading-r3b"
description: >
  The returns desk has two stacks of books on it. The left stack is four
  books, from the bottom up: red, green, green, blue. The right stack is three
  books; reading from the top down they go black, white, yellow. Between the
  two stacks there's the date stamp.
requests:
  - text: "the top book on the left stack"
    targets: ["book-4"]
  - text: "a green book"
    targets: ["book-2", "book-3"]
  - text: "the bottom book of the right stack"
    targets: ["book-5"]
  - text: "the white book"
    targets: ["book-6"]
  - text: "the date stamp"
    targets: ["stamp-1"]
objects:
  - id: "book-1"
    category: "book"
    position: [-0.2, 0.4, 0.02]
    color: "red"
  - id: "book-2"
    category: "book"
    position: [-0.2, 0.4, 0.06]
    rests_on: "book-1"
    color: "green"
  - id: "book-3"
    category: "book"
    position: [-0.2, 0.4, 0.1]
    rests_on: "book-2"
    color: "green"
  - id: "book-4"
    category: "book"
    position: [-0.2, 0.4, 0.14]
    rests_on: "book-3"
    color: "blue"
  - id: "book-5"
    category: "book"
    position: [0.2, 0.4, 0.02]
    color: "yellow"
  - id: "book-6"
    category: "book"
    position: [0.2, 0.4, 0.06]
    rests_on: "book-5"
    color: "white"
  - id: "book-7"
    category: "book"
    position: [0.2, 0.4, 0.1]
    rests_on: "book-6"
    color: "black"
  - id: "stamp-1"
    category: "date stamp"
    position: [0.0, 0.4, 0.04]
