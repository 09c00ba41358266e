name: g11a-lab-bench
batch: "grounding-r11a"
description: >
  A lab bench with a beaker of distilled water, a flask of clear 1M
  hydrochloric acid, a graduated cylinder, a pipette, a box of nitrile
  gloves, a pair of safety goggles, a Bunsen burner, a test tube rack holding
  three test tubes (one with blue copper sulfate solution, two empty), a wash
  bottle, and a lab notebook with a pen lying on top of it.
requests:
  - text: "I should protect my eyes before I start pouring."
    kind: need
    targets: [goggles-1]
  - text: "Which one's corrosive? Move it over to the fume hood."
    kind: property
    targets: [flask-1]
  - text: "A test tube that isn't the blue one."
    kind: negation
    targets: [tube-2, tube-3]
  - text: "I need to measure out exactly 50 mL."
    kind: use
    targets: [cylinder-1]
    why: The graduated cylinder is the measuring glassware for that volume; a beaker is too rough and a pipette is for small volumes.
  - text: "Grab me a piece of glassware, any of it."
    kind: category
    targets: [beaker-1, flask-1, cylinder-1, pipette-1, tube-1, tube-2, tube-3]
    why: Beaker, flask, cylinder, test tubes and the pipette are all lab glassware; the wash bottle is plastic.
  - text: "I have to jot down this reading before I forget it."
    kind: need
    targets: [pen-1, notebook-1]
  - text: "The thing that's holding the tubes, slide it over here."
    kind: reference
    targets: [rack-1]
  - text: "Where did the Kimwipes go?"
    kind: brand
    targets: []
    why: There are no Kimwipes on the bench.
objects:
  - id: beaker-1
    category: beaker
    contents: "distilled water"
    position: [-0.45, 0.35, 0.06]
  - id: flask-1
    category: flask
    contents: "hydrochloric acid"
    concentration: "1M"
    position: [-0.30, 0.45, 0.08]
  - id: cylinder-1
    category: graduated cylinder
    position: [-0.18, 0.40, 0.12]
  - id: pipette-1
    category: pipette
    position: [-0.10, 0.20, 0.01]
  - id: box-1
    category: box
    contents: "nitrile gloves"
    position: [0.00, 0.55, 0.06]
  - id: goggles-1
    category: safety goggles
    position: [0.10, 0.18, 0.03]
  - id: burner-1
    category: bunsen burner
    position: [0.20, 0.45, 0.07]
  - id: rack-1
    category: test tube rack
    position: [0.35, 0.40, 0.05]
  - id: tube-1
    category: test tube
    contents: "copper sulfate solution"
    color: "blue"
    in: rack-1
    position: [0.32, 0.40, 0.08]
  - id: tube-2
    category: test tube
    state: "empty"
    in: rack-1
    position: [0.35, 0.40, 0.08]
  - id: tube-3
    category: test tube
    state: "empty"
    in: rack-1
    position: [0.38, 0.40, 0.08]
  - id: wash-bottle-1
    category: wash bottle
    position: [0.50, 0.30, 0.09]
  - id: notebook-1
    category: notebook
    position: [0.45, 0.15, 0.01]
  - id: pen-1
    category: pen
    rests_on: notebook-1
    position: [0.45, 0.15, 0.02]
