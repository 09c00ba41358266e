name: r12b-chatty-prose-bedside
batch: "reading-r12b"
style: "chatty-prose"
description: >
  My bedside table is honestly where things go to die, so apologies in advance.
  There's the lamp, obviously, which I always forget to switch off, and in front
  of it a glass of water I poured last night and didn't drink because I fell
  asleep halfway through a podcast. My phone is lying face down, plugged in, and
  next to it is the paperback I've been "reading" since about March, bless me.
  There are two black hair ties in there somewhere, I keep buying more and they
  keep multiplying. My sister gave me a tube of hand cream for Christmas and it's
  actually lovely, so that lives there now too. Oh, and there's a little china
  dish with my earrings in it, the silver hoops, because I take them off the
  second I get into bed. Right at the back is the alarm clock, which has been
  flashing 12:00 since the power cut and I've just accepted it.
requests:
  - text: could you pass me my phone
    targets: [phone-1]
  - text: the glass of water
    targets: [glass-1]
  - text: bring me the book I'm reading
    targets: [book-1]
  - text: a hair tie please
    targets: [tie-1, tie-2]
  - text: one of my silver hoops
    targets: [earring-1, earring-2]
  - text: the hand cream
    targets: [tube-1]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.1, 0.3, 0.2]
  - id: glass-1
    category: glass
    position: [-0.1, 0.15, 0.06]
    contents: water
  - id: phone-1
    category: phone
    position: [0.12, 0.15, 0.005]
    state: face down
  - id: book-1
    category: book
    position: [0.15, 0.28, 0.015]
    kind: paperback
  - id: tie-1
    category: hair tie
    position: [0.05, 0.08, 0.003]
    color: black
  - id: tie-2
    category: hair tie
    position: [0.2, 0.08, 0.003]
    color: black
  - id: tube-1
    category: tube
    position: [-0.2, 0.1, 0.015]
    contents: hand cream
  - id: dish-1
    category: dish
    position: [0.05, 0.3, 0.01]
    material: china
    size: little
  - id: earring-1
    category: earring
    position: [0.04, 0.3, 0.012]
    in: dish-1
    color: silver
    kind: hoop
  - id: earring-2
    category: earring
    position: [0.06, 0.31, 0.012]
    in: dish-1
    color: silver
    kind: hoop
  - id: clock-1
    category: alarm clock
    position: [0.1, 0.4, 0.05]
