name: g8a-lab-bench
batch: "grounding-r8a"
description: >
  A lab bench with a beaker of distilled water, a flask of blue copper sulfate
  solution, an empty graduated cylinder, a box of nitrile gloves, a pair of
  safety goggles, a pipette, a Sharpie marker, a lab notebook, a Bunsen burner,
  a test tube rack holding three test tubes, and a bottle of ethanol.
requests:
  - text: I need to move a few drops across to the other tube. What should I use?
    kind: use
    targets: [pipette-1]
  - text: I'm about to handle the copper sulfate and I've got bare hands.
    kind: need
    targets: [box-1]
  - text: Hand me whichever one's flammable.
    kind: property
    targets: [bottle-1]
    why: ethanol is the flammable liquid here
  - text: A liquid that isn't water and won't catch fire.
    kind: combined
    targets: [flask-1]
  - text: pass the Sharpie
    kind: brand
    targets: [marker-1]
  - text: The tubes in that rack, bring me one.
    kind: reference
    targets: [tube-1, tube-2, tube-3]
  - text: The pipette or the graduated cylinder, either works.
    kind: alternative
    targets: [pipette-1, cylinder-1]
  - text: Some protective gear, please.
    kind: category
    targets: [box-1, goggles-1]
objects:
  - {id: beaker-1, category: beaker, contents: distilled water, position: [-0.50, 0.35, 0.06]}
  - {id: flask-1, category: flask, contents: copper sulfate solution, color: blue, position: [-0.38, 0.40, 0.08]}
  - {id: cylinder-1, category: graduated cylinder, state: empty, position: [-0.25, 0.45, 0.12]}
  - {id: box-1, category: box, contents: nitrile gloves, position: [-0.10, 0.60, 0.05]}
  - {id: goggles-1, category: safety goggles, position: [0.00, 0.20, 0.03]}
  - {id: pipette-1, category: pipette, position: [0.10, 0.25, 0.01]}
  - {id: marker-1, category: marker, brand: sharpie, position: [0.18, 0.18, 0.01]}
  - {id: notebook-1, category: notebook, kind: lab notebook, position: [0.30, 0.15, 0.01]}
  - {id: burner-1, category: bunsen burner, position: [0.40, 0.50, 0.06]}
  - {id: rack-1, category: test tube rack, position: [0.20, 0.45, 0.04]}
  - {id: tube-1, category: test tube, in: rack-1, position: [0.17, 0.45, 0.07]}
  - {id: tube-2, category: test tube, in: rack-1, position: [0.20, 0.45, 0.07]}
  - {id: tube-3, category: test tube, in: rack-1, position: [0.23, 0.45, 0.07]}
  - {id: bottle-1, category: bottle, contents: ethanol, position: [0.55, 0.40, 0.10]}
