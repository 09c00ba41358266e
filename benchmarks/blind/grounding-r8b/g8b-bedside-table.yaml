name: g8b-bedside-table
batch: "grounding-r8b"
description: >
  A bedside table with a reading lamp that is switched on, a glass of water, a
  paperback book with a pair of reading glasses lying on it, a phone, an alarm clock, a bottle
  of melatonin, a ChapStick, a box of Kleenex, a pair of foam earplugs and a
  mug of warm chamomile tea.
requests:
  - text: "It's 2am and I still can't fall asleep."
    kind: need
    targets: [bottle-1, mug-1, earplugs-1]
    why: Melatonin, chamomile tea or earplugs could all help someone sleep.
  - text: "Pass me my ChapStick, please."
    kind: brand
    targets: [balm-1]
  - text: "A drink without caffeine, but not plain water."
    kind: combined
    targets: [mug-1]
  - text: "I think I'm about to sneeze."
    kind: need
    targets: [box-1]
  - text: "Which thing will wake me at six?"
    kind: use
    targets: [alarm-1, phone-1]
    why: The alarm clock, or the phone, which can also set an alarm.
  - text: "My glasses or the book, either's fine."
    kind: alternative
    targets: [glasses-1, book-1]
  - text: "It's too bright in here, bring me that lamp so I can turn it down."
    kind: reference
    targets: [lamp-1]
  - text: "An Advil or a Tylenol, if there's one around."
    kind: alternative
    targets: []
    why: The only pills are melatonin.
objects:
  - id: lamp-1
    category: lamp
    kind: reading lamp
    state: "on"
    position: [-0.20, 0.35, 0.20]
  - id: glass-1
    category: glass
    contents: water
    position: [0.10, 0.15, 0.06]
  - id: book-1
    category: book
    kind: paperback
    position: [0.00, 0.25, 0.015]
  - id: glasses-1
    category: glasses
    kind: reading glasses
    position: [0.00, 0.25, 0.04]
    rests_on: book-1
  - id: phone-1
    category: phone
    position: [0.20, 0.10, 0.01]
  - id: alarm-1
    category: alarm clock
    position: [0.22, 0.35, 0.06]
  - id: bottle-1
    category: bottle
    contents: melatonin
    position: [-0.10, 0.10, 0.05]
  - id: balm-1
    category: lip balm
    brand: chapstick
    position: [-0.05, 0.05, 0.01]
  - id: box-1
    category: box
    brand: kleenex
    contents: tissues
    position: [-0.25, 0.10, 0.06]
  - id: earplugs-1
    category: earplugs
    material: foam
    position: [0.12, 0.05, 0.01]
  - id: mug-1
    category: mug
    contents: chamomile tea
    state: warm
    position: [0.15, 0.25, 0.05]
