name: "r3b-chatty-prose-bakery-counter"
style: "chatty-prose"
batch: "reading-r3b"
description: >
  Right, so the counter at the moment, and sorry, it's been absolute chaos
  since six this morning because my son was supposed to open up and of course
  his alarm didn't go off, has a metal tray at the left end with six
  croissants on it, still warm. Behind the tray there are two sourdough
  loaves, a round one and a long one. In the middle there's the glass cake
  stand with the lemon drizzle cake on it, which Mrs Patel has already
  reserved half of, bless her, she comes in every Thursday. On the right
  there's the big jar of oat cookies, and next to it the card reader. The
  baguettes all went over to the café across the road with Tom half an hour
  ago, so there aren't any here, don't go looking for them.
requests:
  - text: "grab me one of those croissants, would you?"
    targets: ["croissant-1", "croissant-2", "croissant-3", "croissant-4", "croissant-5", "croissant-6"]
  - text: "the round loaf, please"
    targets: ["loaf-1"]
  - text: "could you bring me the cake stand itself?"
    targets: ["stand-1"]
  - text: "the jar of cookies"
    targets: ["jar-1"]
  - text: "a baguette, please"
    targets: []
objects:
  - id: "tray-1"
    category: "tray"
    position: [-0.4, 0.2, 0.01]
    material: "metal"
  - id: "croissant-1"
    category: "croissant"
    position: [-0.48, 0.15, 0.04]
    rests_on: "tray-1"
    state: "warm"
  - id: "croissant-2"
    category: "croissant"
    position: [-0.4, 0.15, 0.04]
    rests_on: "tray-1"
    state: "warm"
  - id: "croissant-3"
    category: "croissant"
    position: [-0.32, 0.15, 0.04]
    rests_on: "tray-1"
    state: "warm"
  - id: "croissant-4"
    category: "croissant"
    position: [-0.48, 0.25, 0.04]
    rests_on: "tray-1"
    state: "warm"
  - id: "croissant-5"
    category: "croissant"
    position: [-0.4, 0.25, 0.04]
    rests_on: "tray-1"
    state: "warm"
  - id: "croissant-6"
    category: "croissant"
    position: [-0.32, 0.25, 0.04]
    rests_on: "tray-1"
    state: "warm"
  - id: "loaf-1"
    category: "loaf"
    position: [-0.45, 0.55, 0.06]
    kind: "sourdough"
    shape: "round"
  - id: "loaf-2"
    category: "loaf"
    position: [-0.25, 0.55, 0.05]
    kind: "sourdough"
    shape: "long"
  - id: "stand-1"
    category: "cake stand"
    position: [0.0, 0.4, 0.08]
    material: "glass"
  - id: "cake-1"
    category: "cake"
    position: [0.0, 0.4, 0.2]
    rests_on: "stand-1"
    flavor: "lemon drizzle"
  - id: "jar-1"
    category: "jar"
    position: [0.35, 0.45, 0.1]
    contents: "oat cookies"
  - id: "reader-1"
    category: "card reader"
    position: [0.5, 0.35, 0.02]
