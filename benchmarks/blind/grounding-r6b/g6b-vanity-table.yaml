name: g6b-vanity-table
batch: "grounding-r6b"
description: >
  The vanity table has a red MAC lipstick, a nude Maybelline lipstick, a
  Maybelline mascara, a black eyeliner pencil, a powder compact, a makeup
  brush, a bottle of Garnier micellar water, a jar of cotton pads, a hair tie,
  a tin of bobby pins, a bottle of Chanel No. 5 perfume, a pair of tweezers and
  a hand mirror.
requests:
  - text: "Could I have a spritz of the Chanel?"
    kind: brand
    targets: [bottle-2]
  - text: "A lipstick that isn't the red."
    kind: negation
    targets: [lipstick-2]
  - text: "Something from Maybelline that's not for my lips."
    kind: combined
    targets: [mascara-1]
  - text: "What can I take my makeup off with?"
    kind: use
    targets: [bottle-1, jar-1]
  - text: "My hair keeps falling in my eyes."
    kind: need
    targets: [tie-1, tin-1]
  - text: "I chipped a nail and it keeps snagging on my sweater."
    kind: need
    targets: []
    why: There is no nail file or clipper.
  - text: "I'd like some eye makeup."
    kind: category
    targets: [mascara-1, eyeliner-1]
  - text: "Hand me back the thing I was checking my teeth in."
    kind: reference
    targets: [mirror-1]
objects:
  - id: lipstick-1
    category: lipstick
    brand: mac
    color: red
    position: [-0.35, 0.15, 0.01]
  - id: lipstick-2
    category: lipstick
    brand: maybelline
    color: nude
    position: [-0.30, 0.16, 0.01]
  - id: mascara-1
    category: mascara
    brand: maybelline
    position: [-0.24, 0.14, 0.01]
  - id: eyeliner-1
    category: eyeliner
    kind: pencil
    color: black
    position: [-0.18, 0.12, 0.01]
  - id: compact-1
    category: compact
    contents: powder
    position: [-0.08, 0.20, 0.01]
  - id: brush-1
    category: makeup brush
    position: [0.00, 0.10, 0.01]
  - id: bottle-1
    category: bottle
    brand: garnier
    contents: micellar water
    position: [0.10, 0.40, 0.10]
  - id: jar-1
    category: jar
    contents: cotton pads
    position: [0.18, 0.38, 0.05]
  - id: tie-1
    category: hair tie
    position: [0.22, 0.10, 0.00]
  - id: tin-1
    category: tin
    contents: bobby pins
    position: [0.28, 0.15, 0.01]
  - id: bottle-2
    category: bottle
    brand: chanel
    product: no. 5
    contents: perfume
    position: [0.35, 0.42, 0.07]
  - id: tweezers-1
    category: tweezers
    position: [0.40, 0.10, 0.00]
  - id: mirror-1
    category: hand mirror
    position: [0.48, 0.20, 0.01]
