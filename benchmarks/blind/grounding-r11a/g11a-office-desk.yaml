name: g11a-office-desk
batch: "grounding-r11a"
description: >
  An office desk with an open laptop in the middle, a black Bic ballpoint pen,
  a blue Sharpie, a yellow highlighter, a pad of Post-it notes, a stapler, a
  pair of scissors, a ceramic mug of green tea that was poured this morning
  and has gone cold, a can of Red Bull, a bottle of Advil, and a half-eaten
  granola bar.
requests:
  - text: "Ugh, my head is pounding."
    kind: need
    targets: [bottle-1]
  - text: "Grab me the Sharpie or the highlighter, whichever you can reach."
    kind: alternative
    targets: [marker-1, highlighter-1]
  - text: "I need to cut this receipt in half."
    kind: use
    targets: [scissors-1]
  - text: "Give me a pen, just not the Sharpie, it bleeds through the paper."
    kind: negation
    targets: [pen-1]
    why: The Bic is the only other pen; a highlighter is not what someone means by a pen to write with.
  - text: "The drink I poured first thing this morning is stone cold now. Take it to the sink, would you?"
    kind: reference
    targets: [mug-1]
  - text: "Anything with caffeine on the desk?"
    kind: property
    targets: [mug-1, can-1]
    why: Green tea and Red Bull both contain caffeine.
  - text: "Can I get a snack?"
    kind: category
    targets: [granola-bar-1]
  - text: "Where are my Post-its? Hand them over."
    kind: brand
    targets: [sticky-notes-1]
objects:
  - id: laptop-1
    category: laptop
    state: "open"
    position: [0.00, 0.40, 0.01]
  - id: pen-1
    category: pen
    brand: "bic"
    kind: "ballpoint"
    color: "black"
    position: [0.28, 0.18, 0.01]
  - id: marker-1
    category: marker
    brand: "sharpie"
    color: "blue"
    position: [0.32, 0.22, 0.01]
  - id: highlighter-1
    category: highlighter
    color: "yellow"
    position: [0.36, 0.19, 0.01]
  - id: sticky-notes-1
    category: sticky note pad
    brand: "post-it"
    position: [0.45, 0.30, 0.01]
  - id: stapler-1
    category: stapler
    position: [-0.45, 0.50, 0.03]
  - id: scissors-1
    category: scissors
    position: [-0.38, 0.25, 0.01]
  - id: mug-1
    category: mug
    material: "ceramic"
    contents: "green tea"
    state: "cold"
    position: [-0.30, 0.40, 0.05]
  - id: can-1
    category: can
    brand: "red bull"
    contents: "energy drink"
    position: [0.50, 0.50, 0.06]
  - id: bottle-1
    category: pill bottle
    brand: "advil"
    contents: "ibuprofen"
    position: [-0.52, 0.60, 0.05]
  - id: granola-bar-1
    category: granola bar
    state: "half-eaten"
    position: [0.20, 0.15, 0.01]
