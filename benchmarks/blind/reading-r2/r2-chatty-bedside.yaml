name: "r2-chatty-bedside"
batch: "reading-r2"
style: "chatty-prose"
description: "I'm in bed with a stinking cold, which is just my luck the week before the holidays, and my partner has popped out to the chemist, so I'm asking you instead. On my bedside table, at the back, there's the lamp, and it's switched on because I can't face getting up to turn it off. In front of the lamp is a glass of water. To the left of the glass there's the paperback I've been failing to finish since August - a thriller, supposedly, though I can't even remember who the killer is meant to be at this point. My phone is face down on the right, and the alarm clock is behind the phone, next to the lamp. Oh, and there's a box of tissues right at the front, which honestly is the most important thing up there today."
requests:
  - text: "something to drink"
    targets: ["glass-1"]
  - text: "my book"
    targets: ["book-1"]
  - text: "could I have a tissue"
    targets: ["box-1"]
  - text: "the TV remote"
    targets: []
objects:
  - id: "lamp-1"
    category: "lamp"
    position: [0.0, 0.36, 0.15]
    state: "on"
  - id: "glass-1"
    category: "glass"
    position: [0.0, 0.2, 0.06]
    contents: "water"
  - id: "book-1"
    category: "book"
    position: [-0.15, 0.2, 0.015]
    kind: "paperback"
    genre: "thriller"
  - id: "phone-1"
    category: "phone"
    position: [0.15, 0.2, 0.005]
    state: "face down"
  - id: "clock-1"
    category: "alarm clock"
    position: [0.15, 0.36, 0.05]
  - id: "box-1"
    category: "box"
    position: [0.0, 0.06, 0.05]
    contents: "tissue"
