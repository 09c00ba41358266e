name: g4b-sickbed-tray
batch: "grounding-r4b"
description: >
  A bedside tray for someone with a bad cold. There is a bottle of Tylenol, a
  box of Sudafed, a bottle of Robitussin cough syrup, a glass of water, a bowl
  of hot chicken soup, a spoon, a box of Puffs tissues, a digital thermometer,
  a mug of hot tea with honey, a bag of Halls cough drops, a bottle of Canada
  Dry ginger ale, and a box of saltine crackers.
requests:
  - text: "My throat is killing me."
    kind: need
    targets: [bottle-2, bag-1, mug-1]
    why: "Cough syrup, cough drops and hot honey tea all soothe a sore throat."
  - text: "Is there any medicine on the tray?"
    kind: category
    targets: [bottle-1, box-1, bottle-2, bag-1]
    why: "Tylenol, Sudafed, Robitussin and medicated Halls drops."
  - text: "The Sudafed, please."
    kind: brand
    targets: [box-1]
  - text: "Anything warm?"
    kind: property
    targets: [bowl-1, mug-1]
  - text: "A drink, but not the water."
    kind: negation
    targets: [mug-1, bottle-3]
    why: "Tea and ginger ale; soup is food and the cough syrup is medicine."
  - text: "What do I eat this soup with?"
    kind: use
    targets: [spoon-1]
  - text: "That tea you made me, I'll have it now."
    kind: reference
    targets: [mug-1]
  - text: "Something plain to nibble on that isn't hot."
    kind: combined
    targets: [box-3]
    why: "Saltines are plain and cold; the soup is hot."
objects:
  - id: bottle-1
    category: pill bottle
    contents: acetaminophen
    brand: tylenol
    position: [-0.25, 0.10, 0.04]
  - id: box-1
    category: box
    contents: decongestant
    brand: sudafed
    position: [-0.15, 0.12, 0.02]
  - id: bottle-2
    category: bottle
    contents: cough syrup
    brand: robitussin
    position: [-0.05, 0.15, 0.07]
  - id: glass-1
    category: glass
    contents: water
    position: [0.20, 0.25, 0.06]
  - id: bowl-1
    category: bowl
    contents: chicken soup
    state: hot
    position: [0.00, 0.30, 0.04]
  - id: spoon-1
    category: spoon
    position: [0.12, 0.30, 0.01]
  - id: box-2
    category: box
    contents: tissues
    brand: puffs
    position: [-0.30, 0.35, 0.06]
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.25, 0.10, 0.01]
  - id: mug-1
    category: mug
    contents: tea with honey
    state: hot
    position: [0.30, 0.35, 0.05]
  - id: bag-1
    category: bag
    contents: cough drops
    brand: halls
    position: [0.10, 0.08, 0.02]
  - id: bottle-3
    category: bottle
    contents: ginger ale
    brand: canada dry
    position: [-0.20, 0.45, 0.10]
  - id: box-3
    category: box
    contents: saltine crackers
    position: [0.05, 0.45, 0.05]
