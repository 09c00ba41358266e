name: g13b-study-desk
batch: "grounding-r13b"
description: >
  A student's desk has a MacBook laptop, a TI-84 graphing calculator, a can of
  Monster energy drink, an empty can of Red Bull, a bottle of Smartwater, a
  stack of index cards, a yellow highlighter, a pink highlighter, a Pilot G2
  gel pen, a banana, a pair of AirPods in their case, and a textbook.
requests:
  - text: "Could I get an energy drink?"
    kind: category
    targets: [can-1]
    why: "The Red Bull can is empty."
  - text: "Is there anything here that needs charging? Bring it over."
    kind: property
    targets: [laptop-1, calculator-1, airpods-1]
    why: "The laptop, the calculator and the AirPods all run on batteries."
  - text: "I want to make flashcards for the exam."
    kind: use
    targets: [cards-1]
  - text: "Could I borrow the G2?"
    kind: brand
    targets: [pen-1]
  - text: "A highlighter that isn't yellow."
    kind: negation
    targets: [highlighter-2]
  - text: "That can's empty, hand it here and I'll recycle it."
    kind: reference
    targets: [can-2]
  - text: "Something to drink without caffeine."
    kind: combined
    targets: [bottle-1]
objects:
  - id: laptop-1
    category: laptop
    brand: apple
    model: macbook
    position: [0.00, 0.40, 0.01]
  - id: calculator-1
    category: calculator
    brand: texas instruments
    model: ti-84
    kind: graphing
    position: [-0.35, 0.20, 0.01]
  - id: can-1
    category: can
    brand: monster
    contents: energy drink
    position: [0.35, 0.35, 0.08]
  - id: can-2
    category: can
    brand: red bull
    contents: energy drink
    state: empty
    position: [0.45, 0.30, 0.07]
  - id: bottle-1
    category: bottle
    brand: smartwater
    contents: water
    position: [0.50, 0.45, 0.12]
  - id: cards-1
    category: index cards
    position: [-0.20, 0.10, 0.01]
  - id: highlighter-1
    category: highlighter
    color: yellow
    position: [-0.10, 0.08, 0.01]
  - id: highlighter-2
    category: highlighter
    color: pink
    position: [-0.05, 0.08, 0.01]
  - id: pen-1
    category: pen
    brand: pilot
    model: g2
    kind: gel pen
    position: [0.05, 0.08, 0.01]
  - id: banana-1
    category: banana
    position: [0.30, 0.12, 0.02]
  - id: airpods-1
    category: earbuds
    brand: apple
    model: airpods
    position: [0.20, 0.15, 0.02]
  - id: textbook-1
    category: textbook
    position: [-0.40, 0.45, 0.03]
