name: g7b-lab-bench
batch: "grounding-r7b"
description: >
  A chemistry lab bench. There is a beaker of distilled water, a beaker of
  dilute hydrochloric acid, an Erlenmeyer flask of blue copper sulfate solution,
  a plastic pipette and an empty graduated cylinder. A pair of safety goggles, a
  box of nitrile gloves, a Bunsen burner, a thermometer, crucible tongs and a
  wash bottle of ethanol sit nearby, along with a lab notebook and a Pilot pen.
requests:
  - text: "Pass me a piece of glassware."
    kind: category
    targets: [beaker-1, beaker-2, flask-1, cylinder-1]
    why: "Beakers, the flask and the graduated cylinder are glassware; the pipette is plastic."
  - text: "Can I borrow the Pilot for a sec?"
    kind: brand
    targets: [pen-1]
  - text: "Which of these is corrosive? Hand it to me carefully."
    kind: property
    targets: [beaker-2]
  - text: "I need to get these readings down before I lose them."
    kind: need
    targets: [notebook-1, pen-1]
  - text: "Something to lift a hot crucible off the tripod."
    kind: use
    targets: [tongs-1]
  - text: "The beaker that doesn't have acid in it."
    kind: negation
    targets: [beaker-1]
  - text: "A test tube or a petri dish, whichever's free."
    kind: alternative
    targets: []
    why: "There are no test tubes or petri dishes on the bench."
  - text: "The blue stuff I mixed up earlier."
    kind: reference
    targets: [flask-1]
objects:
  - id: beaker-1
    category: beaker
    contents: distilled water
    position: [-0.40, 0.30, 0.05]
  - id: beaker-2
    category: beaker
    contents: hydrochloric acid
    position: [-0.30, 0.32, 0.05]
  - id: flask-1
    category: flask
    type: erlenmeyer
    contents: copper sulfate solution
    color: blue
    position: [-0.18, 0.35, 0.07]
  - id: pipette-1
    category: pipette
    material: plastic
    position: [-0.10, 0.15, 0.005]
  - id: cylinder-1
    category: graduated cylinder
    state: empty
    position: [-0.02, 0.40, 0.12]
  - id: goggles-1
    category: safety goggles
    position: [0.10, 0.15, 0.03]
  - id: box-1
    category: box
    contents: nitrile gloves
    position: [0.25, 0.45, 0.05]
  - id: burner-1
    category: bunsen burner
    position: [0.05, 0.50, 0.08]
  - id: thermometer-1
    category: thermometer
    position: [0.18, 0.20, 0.005]
  - id: tongs-1
    category: crucible tongs
    position: [0.28, 0.20, 0.01]
  - id: bottle-1
    category: wash bottle
    contents: ethanol
    position: [0.40, 0.35, 0.09]
  - id: notebook-1
    category: notebook
    position: [0.45, 0.15, 0.01]
  - id: pen-1
    category: pen
    brand: pilot
    position: [0.52, 0.18, 0.015]
