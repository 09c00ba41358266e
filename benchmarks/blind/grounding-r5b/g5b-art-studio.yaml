name: g5b-art-studio
batch: "grounding-r5b"
description: >
  An art studio table with a tin of Winsor & Newton watercolor paints, a jar
  of murky rinse water, a mug holding three paintbrushes (a wide flat brush,
  a thin round brush and a fan brush), a palette knife, a tube of white
  acrylic paint, a tube of ultramarine blue acrylic paint, a sketchbook, a
  kneaded eraser, a box of Prismacolor colored pencils, a craft knife, and a
  half-eaten granola bar.
requests:
  - text: "Pass me a brush, any brush."
    kind: category
    targets: [brush-1, brush-2, brush-3]
  - text: "Can I borrow the Prismacolors for a sec?"
    kind: brand
    targets: [box-1]
  - text: "Is there anything with a proper blade on it?"
    kind: property
    targets: [knife-2]
    why: "The craft knife has a blade; the palette knife is blunt."
  - text: "I skipped lunch and I'm starving."
    kind: need
    targets: [bar-1]
  - text: "A brush that isn't the fan one."
    kind: negation
    targets: [brush-1, brush-2]
  - text: "That water's filthy, give it here so I can dump it."
    kind: reference
    targets: [jar-1]
  - text: "Something to mix the paint on my palette with."
    kind: use
    targets: [knife-1]
    why: "A palette knife is the tool for mixing paint on a palette."
  - text: "Blue paint, and I mean the acrylic, not the watercolors."
    kind: combined
    targets: [tube-2]
objects:
  - id: tin-1
    category: paint set
    kind: watercolor
    brand: "winsor & newton"
    material: tin
    position: [-0.35, 0.40, 0.01]
  - id: jar-1
    category: jar
    contents: water
    state: dirty
    position: [-0.15, 0.55, 0.06]
  - id: mug-1
    category: mug
    position: [0.00, 0.60, 0.05]
  - id: brush-1
    category: paintbrush
    kind: flat
    width: wide
    position: [-0.01, 0.60, 0.12]
    in: mug-1
  - id: brush-2
    category: paintbrush
    kind: round
    width: thin
    position: [0.00, 0.61, 0.12]
    in: mug-1
  - id: brush-3
    category: paintbrush
    kind: fan
    position: [0.01, 0.59, 0.12]
    in: mug-1
  - id: knife-1
    category: palette knife
    position: [-0.10, 0.25, 0.005]
  - id: tube-1
    category: tube
    contents: acrylic paint
    color: white
    position: [0.10, 0.25, 0.015]
  - id: tube-2
    category: tube
    contents: acrylic paint
    color: blue
    position: [0.16, 0.27, 0.015]
  - id: sketchbook-1
    category: sketchbook
    position: [0.00, 0.15, 0.01]
  - id: eraser-1
    category: eraser
    kind: kneaded
    position: [0.25, 0.15, 0.01]
  - id: box-1
    category: box
    contents: colored pencils
    brand: prismacolor
    position: [0.35, 0.45, 0.01]
  - id: knife-2
    category: craft knife
    position: [0.30, 0.25, 0.005]
  - id: bar-1
    category: granola bar
    state: half-eaten
    position: [0.45, 0.60, 0.01]
