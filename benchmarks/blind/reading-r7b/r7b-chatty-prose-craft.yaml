name: r7b-chatty-prose-craft
batch: "reading-r7b"
style: "chatty-prose"
description: >
  So this is the craft table in the back room, which honestly is more of a
  disaster zone these days. Maya has been making birthday cards for everyone
  in her class, all twenty-two of them, bless her, so there's a glue stick
  that's lost its lid and a pair of those safety scissors with the orange
  handles. There's also a jar of pink glitter that I keep begging her to close
  before the cat gets into it again. (The gold ran out on Tuesday and there
  was a minor meltdown, so it's pink or nothing now.) Two finished cards are
  drying on the right-hand side, one with a dinosaur on it and one with a
  rainbow, and there's a half-done one in front of her chair that doesn't
  have a drawing yet. The box of crayons is there, obviously, and my coffee
  mug, which I really should take back to the kitchen.
requests:
  - text: pass me the glitter
    targets: [jar-1]
  - text: one of the finished cards
    targets: [card-1, card-2]
  - text: the card with the rainbow on it
    targets: [card-2]
  - text: can you find the gold glitter
    targets: []
  - text: the scissors
    targets: [scissors-1]
  - text: my mug
    targets: [mug-1]
objects:
  - id: glue-stick-1
    category: glue stick
    position: [-0.20, 0.30, 0.04]
    state: no lid
  - id: scissors-1
    category: scissors
    position: [-0.05, 0.25, 0.01]
    kind: safety
    color: orange
  - id: jar-1
    category: jar
    position: [-0.10, 0.55, 0.04]
    contents: glitter
    color: pink
    state: open
  - id: card-1
    category: card
    position: [0.40, 0.40, 0.002]
    state: finished
    pattern: dinosaur
  - id: card-2
    category: card
    position: [0.45, 0.60, 0.002]
    state: finished
    pattern: rainbow
  - id: card-3
    category: card
    position: [0.05, 0.12, 0.002]
    state: half-done
  - id: box-1
    category: box
    position: [-0.40, 0.50, 0.03]
    contents: crayons
  - id: mug-1
    category: mug
    position: [-0.45, 0.70, 0.05]
    kind: coffee
