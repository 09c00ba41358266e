name: r11b-brands-desk
batch: "reading-r11b"
style: "brands"
description: >
  My desk at work: the MacBook open in the middle, a black Moleskine to its left, two Sharpies
  (one black, one red) and a Bic biro in front of it. A can of Red Bull on the right, half
  drunk. A pad of yellow Post-its stuck to nothing in particular, and my copy of Thinking,
  Fast and Slow, which I have been "reading" since March.
requests:
  - text: pass me a Sharpie
    targets: [marker-1, marker-2]
  - text: the red marker
    targets: [marker-2]
  - text: the Red Bull
    targets: [can-1]
  - text: something to write with
    targets: [marker-1, marker-2, pen-1]
  - text: the Moleskine
    targets: [notebook-1]
  - text: the book
    targets: [book-1]
  - text: the Post-its
    targets: [pad-1]
objects:
  - {id: laptop-1, category: laptop, position: [0.0, 0.4, 0.1], brand: apple, model: macbook, state: open}
  - {id: notebook-1, category: notebook, position: [-0.35, 0.4, 0.01], brand: moleskine, color: black}
  - {id: marker-1, category: marker, position: [-0.05, 0.15, 0.008], brand: sharpie, color: black}
  - {id: marker-2, category: marker, position: [0.0, 0.15, 0.008], brand: sharpie, color: red}
  - {id: pen-1, category: pen, position: [0.05, 0.15, 0.005], brand: bic, kind: biro}
  - {id: can-1, category: can, position: [0.45, 0.35, 0.06], brand: red bull, state: half drunk}
  - {id: pad-1, category: sticky notes, position: [0.3, 0.15, 0.005], brand: post-it, color: yellow}
  - {id: book-1, category: book, position: [-0.4, 0.15, 0.02], title: "thinking, fast and slow"}
