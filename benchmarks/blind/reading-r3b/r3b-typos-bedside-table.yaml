name: "r3b-typos-bedside-table"
style: "typos"
batch: "reading-r3b"
description: >
  bedsied table: lamp at the bakc, alarm clcok, a stakc of three books - the
  top one is bleu, the other two are green - a galss of wtaer, and my reading
  glasess in thier case.
requests:
  - text: "the blue book"
    targets: ["book-3"]
  - text: "a green book"
    targets: ["book-1", "book-2"]
  - text: "my glasses"
    targets: ["glasses-1"]
  - text: "the alarm clock"
    targets: ["clock-1"]
objects:
  - id: "lamp-1"
    category: "lamp"
    position: [0.0, 0.35, 0.2]
  - id: "clock-1"
    category: "alarm clock"
    position: [-0.15, 0.15, 0.05]
  - id: "book-1"
    category: "book"
    position: [0.15, 0.15, 0.015]
    color: "green"
  - id: "book-2"
    category: "book"
    position: [0.15, 0.15, 0.045]
    rests_on: "book-1"
    color: "green"
  - id: "book-3"
    category: "book"
    position: [0.15, 0.15, 0.075]
    rests_on: "book-2"
    color: "blue"
  - id: "glass-1"
    category: "glass"
    position: [-0.05, 0.2, 0.06]
    contents: "water"
  - id: "case-1"
    category: "case"
    position: [0.05, 0.05, 0.015]
  - id: "glasses-1"
    category: "glasses"
    position: [0.05, 0.05, 0.015]
    in: "case-1"
    kind: "reading"
