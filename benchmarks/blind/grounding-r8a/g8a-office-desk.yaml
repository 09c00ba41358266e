name: g8a-office-desk
batch: "grounding-r8a"
description: >
  An office desk with a closed silver laptop, a black Bic ballpoint pen, a blue
  Pilot G2 gel pen, a yellow Sharpie highlighter, a pad of yellow Post-it notes,
  a red stapler, a pair of scissors, a half-full mug of green tea, a can of Red
  Bull, and a bag of almonds.
requests:
  - text: Phone's ringing, I need to jot a number down, quick!
    kind: need
    targets: [pen-1, pen-2, sticky-1]
    why: either pen writes it down, and the Post-its are something to write it on; a highlighter is a poor thing to write a number with
  - text: Is that tea still warm? Bring it over here.
    kind: reference
    targets: [mug-1]
  - text: Bic or Pilot, I'm not fussy.
    kind: alternative
    targets: [pen-1, pen-2]
  - text: I want the important lines in this report to jump out. What can I use?
    kind: use
    targets: [highlighter-1]
  - text: the gel one, the pen that isn't black
    kind: combined
    targets: [pen-2]
  - text: something crunchy to nibble on while I work
    kind: property
    targets: [bag-1]
  - text: Could you get me a drink?
    kind: category
    targets: [mug-1, can-1]
  - text: Toss me the Post-its.
    kind: brand
    targets: [sticky-1]
objects:
  - {id: laptop-1, category: laptop, color: silver, state: closed, position: [0.00, 0.45, 0.01]}
  - {id: pen-1, category: pen, brand: bic, kind: ballpoint, color: black, position: [-0.30, 0.20, 0.01]}
  - {id: pen-2, category: pen, brand: pilot, kind: gel, color: blue, position: [-0.26, 0.24, 0.01]}
  - {id: highlighter-1, category: highlighter, brand: sharpie, color: yellow, position: [-0.20, 0.18, 0.01]}
  - {id: sticky-1, category: sticky notes, brand: post-it, color: yellow, position: [-0.38, 0.35, 0.01]}
  - {id: stapler-1, category: stapler, color: red, position: [0.35, 0.40, 0.03]}
  - {id: scissors-1, category: scissors, position: [0.28, 0.25, 0.01]}
  - {id: mug-1, category: mug, contents: green tea, state: half-full, position: [0.42, 0.18, 0.05]}
  - {id: can-1, category: energy drink, brand: red bull, position: [0.50, 0.30, 0.06]}
  - {id: bag-1, category: bag, contents: almonds, position: [-0.48, 0.50, 0.04]}
