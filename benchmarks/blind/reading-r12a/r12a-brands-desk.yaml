name: r12a-brands-desk
batch: "reading-r12a"
style: "brands"
description: >
  On my desk right now: a can of Coke, a black Sharpie, two Bic biros, my
  iPhone lying face down, the MacBook, a pad of Post-its, and my battered copy
  of The Hobbit.
requests:
  - text: pass me the Sharpie
    targets: [marker-1]
  - text: can I borrow a Bic
    targets: [pen-1, pen-2]
  - text: my Coke
    targets: [can-1]
  - text: bring me The Hobbit
    targets: [book-1]
  - text: something to write with
    targets: [marker-1, pen-1, pen-2]
  - text: my phone
    targets: [phone-1]
objects:
  - id: can-1
    category: can
    position: [0.4, 0.45, 0.06]
    brand: coca-cola
  - id: marker-1
    category: marker
    position: [0.25, 0.15, 0.008]
    brand: sharpie
    color: black
  - id: pen-1
    category: pen
    position: [0.3, 0.12, 0.005]
    brand: bic
  - id: pen-2
    category: pen
    position: [0.33, 0.13, 0.005]
    brand: bic
  - id: phone-1
    category: phone
    position: [-0.3, 0.15, 0.005]
    brand: apple
    model: iphone
    state: face down
  - id: laptop-1
    category: laptop
    position: [0.0, 0.4, 0.01]
    brand: apple
    model: macbook
  - id: pad-1
    category: notepad
    position: [-0.15, 0.15, 0.008]
    brand: post-it
  - id: book-1
    category: book
    position: [-0.4, 0.45, 0.015]
    title: the hobbit
    state: battered
