name: g11b-lab-bench
batch: "grounding-r11b"
description: >
  A lab bench with a large beaker of distilled water, a small empty beaker, an
  Erlenmeyer flask of ethanol, a plastic pipette, a pair of safety goggles, a
  box of nitrile gloves, a black Sharpie, a glass thermometer, a test tube rack
  holding one test tube of blue copper sulfate solution and one empty test
  tube, a squeeze bottle of acetone, a kitchen timer, and somebody's mug of
  coffee.
requests:
  - text: "I have to protect my eyes before I start this."
    kind: need
    targets: [goggles-1]
  - text: "What can I label these tubes with?"
    kind: use
    targets: [marker-1]
  - text: "Which of these is flammable?"
    kind: property
    targets: [flask-1, bottle-1]
    why: "Ethanol and acetone both burn; water and copper sulfate solution do not."
  - text: "A test tube, not the one with the blue stuff in it."
    kind: negation
    targets: [tube-2]
  - text: "Whose coffee is that? It can't stay on the bench, pass it to me."
    kind: reference
    targets: [mug-1]
  - text: "I need a beaker."
    kind: category
    targets: [beaker-1, beaker-2]
  - text: "The bigger beaker, the one with the water."
    kind: combined
    targets: [beaker-1]
  - text: "Is there a Bunsen burner or a hot plate?"
    kind: alternative
    targets: []
    why: "Neither is on the bench."
objects:
  - id: beaker-1
    category: beaker
    contents: distilled water
    size: 2
    position: [-0.40, 0.40, 0.07]
  - id: beaker-2
    category: beaker
    state: empty
    size: 1
    position: [-0.30, 0.35, 0.04]
  - id: flask-1
    category: erlenmeyer flask
    contents: ethanol
    position: [-0.15, 0.45, 0.08]
  - id: pipette-1
    category: pipette
    material: plastic
    position: [-0.05, 0.15, 0.01]
  - id: goggles-1
    category: safety goggles
    position: [0.45, 0.15, 0.03]
  - id: box-1
    category: box
    contents: nitrile gloves
    position: [0.45, 0.45, 0.05]
  - id: marker-1
    category: marker
    brand: "sharpie"
    color: black
    position: [0.05, 0.12, 0.01]
  - id: thermometer-1
    category: thermometer
    material: glass
    position: [0.12, 0.14, 0.01]
  - id: rack-1
    category: test tube rack
    position: [0.15, 0.40, 0.05]
  - id: tube-1
    category: test tube
    contents: copper sulfate solution
    color: blue
    position: [0.12, 0.40, 0.07]
    in: rack-1
  - id: tube-2
    category: test tube
    state: empty
    position: [0.18, 0.40, 0.07]
    in: rack-1
  - id: bottle-1
    category: squeeze bottle
    contents: acetone
    position: [0.30, 0.42, 0.08]
  - id: timer-1
    category: timer
    position: [0.28, 0.15, 0.03]
  - id: mug-1
    category: mug
    contents: coffee
    position: [-0.35, 0.12, 0.05]
