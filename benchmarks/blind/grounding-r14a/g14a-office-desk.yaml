name: g14a-office-desk
batch: "grounding-r14a"
description: >
  An office desk holds a black Sharpie marker, a blue Bic ballpoint pen, a red
  Pilot gel pen and a yellow highlighter. There is a stapler, a pair of
  scissors, a pad of yellow Post-it notes, and a mug with two pencils standing
  in it. Off to the right are a bottle of Advil, a can of Red Bull and a box of
  tissues.
requests:
  - text: "Pass me the Sharpie real quick."
    kind: brand
    targets: [marker-1]
  - text: "Hand me a pen, any pen."
    kind: category
    targets: [pen-1, pen-2]
    why: a marker or a highlighter is not what people mean by a pen
  - text: "I've had a splitting headache since the meeting."
    kind: need
    targets: [bottle-1]
  - text: "Got a paper clip I could use?"
    kind: category
    targets: []
    why: there is a stapler but no paper clips
  - text: "A pen that isn't the Bic, please."
    kind: negation
    targets: [pen-2]
  - text: "Is anything here going to wake me up? I need caffeine."
    kind: property
    targets: [can-1]
  - text: "Either a pencil or the highlighter, whichever's closer."
    kind: alternative
    targets: [pencil-1, pencil-2, highlighter-1]
  - text: "Can I borrow one of the ones in the mug?"
    kind: reference
    targets: [pencil-1, pencil-2]
objects:
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.40, 0.20, 0.01]
  - id: pen-1
    category: pen
    brand: bic
    color: blue
    kind: ballpoint
    position: [-0.32, 0.18, 0.01]
  - id: pen-2
    category: pen
    brand: pilot
    color: red
    kind: gel
    position: [-0.26, 0.22, 0.01]
  - id: highlighter-1
    category: highlighter
    color: yellow
    position: [-0.20, 0.16, 0.01]
  - id: stapler-1
    category: stapler
    position: [-0.05, 0.35, 0.03]
  - id: scissors-1
    category: scissors
    position: [0.05, 0.15, 0.01]
  - id: notes-1
    category: sticky note
    brand: post-it
    color: yellow
    position: [0.00, 0.25, 0.01]
  - id: mug-1
    category: mug
    position: [-0.15, 0.45, 0.05]
  - id: pencil-1
    category: pencil
    position: [-0.15, 0.45, 0.10]
    in: mug-1
  - id: pencil-2
    category: pencil
    position: [-0.14, 0.46, 0.10]
    in: mug-1
  - id: bottle-1
    category: bottle
    brand: advil
    contents: ibuprofen
    position: [0.30, 0.40, 0.05]
  - id: can-1
    category: energy drink
    brand: red bull
    position: [0.38, 0.30, 0.06]
  - id: tissues-1
    category: tissue box
    position: [0.45, 0.50, 0.05]
