name: g11a-bedside-table
batch: "grounding-r11a"
description: >
  A bedside table with a lamp that is switched on, an iPhone charging on a
  cable, a paperback novel with a pair of reading glasses lying on top of it,
  a glass of water, a
  bottle of melatonin, a tube of Burt's Bees lip balm, a tub of Vicks
  VapoRub, a box of Kleenex, a ticking alarm clock, and a mug of chamomile
  tea that's still warm.
requests:
  - text: "I just can't fall asleep tonight."
    kind: need
    targets: [bottle-1, mug-1]
    why: Melatonin and chamomile tea are both things people take to help them sleep.
  - text: "Something warm to sip on?"
    kind: property
    targets: [mug-1]
  - text: "Pass me a Kleenex."
    kind: brand
    targets: [tissues-1]
  - text: "I'm thirsty, but not for tea."
    kind: negation
    targets: [glass-1]
  - text: "Anything for my blocked nose, other than tissues?"
    kind: combined
    targets: [tub-1]
  - text: "Is there any medicine over there?"
    kind: category
    targets: [bottle-1, tub-1]
    why: Melatonin and Vicks are the medicinal things; lip balm is not medicine.
  - text: "My glasses or my phone, whichever's nearer your hand."
    kind: alternative
    targets: [glasses-1, phone-1]
  - text: "That thing ticking away is driving me nuts. Stick it in the drawer."
    kind: reference
    targets: [clock-1]
objects:
  - id: lamp-1
    category: lamp
    state: "on"
    position: [-0.18, 0.30, 0.20]
  - id: phone-1
    category: phone
    brand: "iphone"
    state: "charging"
    position: [0.05, 0.12, 0.01]
  - id: book-1
    category: book
    kind: "paperback"
    position: [0.12, 0.25, 0.02]
  - id: glasses-1
    category: reading glasses
    rests_on: book-1
    position: [0.12, 0.25, 0.04]
  - id: glass-1
    category: glass
    contents: "water"
    position: [0.20, 0.40, 0.06]
  - id: bottle-1
    category: bottle
    contents: "melatonin"
    position: [-0.05, 0.38, 0.05]
  - id: lip-balm-1
    category: lip balm
    brand: "burt's bees"
    position: [-0.02, 0.20, 0.01]
  - id: tub-1
    category: tub
    brand: "vicks"
    product: "vaporub"
    position: [0.08, 0.42, 0.02]
  - id: tissues-1
    category: tissue box
    brand: "kleenex"
    position: [-0.20, 0.10, 0.05]
  - id: clock-1
    category: alarm clock
    position: [0.22, 0.15, 0.05]
  - id: mug-1
    category: mug
    contents: "chamomile tea"
    state: "warm"
    position: [0.25, 0.30, 0.05]
