name: "g3b-lab-bench"
batch: "grounding-r3b"
description: >
  A chemistry lab bench during a practical session, with glassware, a Bunsen
  burner that has just been switched off and safety gear.
requests:
  - text: "pass the Sharpie?"
    kind: "brand"
    targets: ["sharpie"]
  - text: "a beaker, but NOT the acid one!"
    kind: "negation"
    targets: ["beakerwater"]
  - text: "is there anything flammable? get it away from the burner"
    kind: "property"
    targets: ["washbottle"]
    why: "Ethanol is flammable."
  - text: "an empty glass container"
    kind: "combined"
    targets: ["flask", "petri"]
  - text: "that thing I just switched off, it's still hot, push it to the back"
    kind: "reference"
    targets: ["burner"]
  - text: "goggles or gloves, I need something on before I pour"
    kind: "alternative"
    targets: ["goggles", "gloves"]
objects:
  - id: "beakerwater"
    category: "beaker"
    contents: "distilled water"
    material: "glass"
    position: [-0.30, 0.35, 0.06]
  - id: "beakeracid"
    category: "beaker"
    contents: "hydrochloric acid"
    material: "glass"
    position: [-0.20, 0.40, 0.06]
  - id: "flask"
    category: "conical flask"
    material: "glass"
    state: "empty"
    position: [-0.05, 0.45, 0.08]
  - id: "petri"
    category: "petri dish"
    material: "glass"
    state: "empty"
    position: [0.10, 0.30, 0.01]
  - id: "pipette"
    category: "pipette"
    position: [0.00, 0.20, 0.01]
  - id: "rack"
    category: "test tube rack"
    position: [0.25, 0.50, 0.06]
  - id: "burner"
    category: "bunsen burner"
    state: "hot"
    position: [0.20, 0.30, 0.07]
  - id: "goggles"
    category: "safety goggles"
    position: [-0.38, 0.18, 0.03]
  - id: "gloves"
    category: "box"
    contents: "nitrile gloves"
    position: [0.40, 0.25, 0.06]
  - id: "notebook"
    category: "lab notebook"
    position: [0.30, 0.15, 0.01]
  - id: "sharpie"
    category: "marker"
    brand: "sharpie"
    color: "black"
    position: [0.15, 0.12, 0.01]
  - id: "washbottle"
    category: "wash bottle"
    contents: "ethanol"
    position: [-0.10, 0.25, 0.08]
